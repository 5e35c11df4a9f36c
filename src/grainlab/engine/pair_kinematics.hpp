#pragma once
// The geometry and kinematics of a particle pair as a contact law sees them: branch vector to
// j's periodic image, unit normal, overlap, lever arms and the relative velocity of the
// contact points (with the affine part of a deforming cell). Shared by the readers of the
// present contact state; it mirrors the force sweep (contact_forces.hpp).
#include <cmath>
#include <cstdint>
#include <optional>

#include "grainlab/boundary/velocity_gradient.hpp"
#include "grainlab/contact/contact_state.hpp"
#include "grainlab/contact/ellipse_geometry.hpp"
#include "grainlab/contact/start_frame.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/engine/ellipse_frames.hpp"

namespace grainlab::engine {

struct PairGeometry {
    Vec3 branch;  // x_j + shift - x_i: from i's centre to the centre of j's image
    Vec3 normal;  // unit, from i towards j
    double overlap = 0.0;
    double arm_i = 0.0, arm_j = 0.0;  // centre to contact point (radius less half the overlap)
    // Ellipses (2D): the contact point is off the line of centres, so the lever arms from
    // each centre to it (contact/ellipse_geometry.hpp) replace arm * normal.
    bool offset = false;
    Vec3 lever_i{}, lever_j{};
};

inline contact::Ellipse ellipse_of(const ParticleStore& p, std::uint32_t i, const Vec3& centre) {
    return {centre, p.radius[i], p.semi_minor[i], p.orientation[i]};
}

// The geometry of i and j's image shifted by `shift`; empty when they do not touch.
inline std::optional<PairGeometry> touching_pair(const ParticleStore& p, std::uint32_t i,
                                                 std::uint32_t j, const Vec3& shift) {
    const Vec3 branch = p.position[j] + shift - p.position[i];
    const double reach = p.radius[i] + p.radius[j];
    const double dist2 = norm2(branch);
    if (dist2 >= reach * reach) return std::nullopt;
    if (p.ellipses()) {  // the bounding circles touch: do the ellipses?
        const Vec3 centre_j = p.position[i] + branch;
        const auto c = contact::ellipse_contact(ellipse_of(p, i, p.position[i]),
                                                ellipse_of(p, j, centre_j));
        if (!c) return std::nullopt;
        return PairGeometry{branch, c->normal, c->overlap, 0.0, 0.0, true,
                            c->point - p.position[i], c->point - centre_j};
    }
    const double dist = std::sqrt(dist2);
    const double overlap = reach - dist;
    return PairGeometry{branch, branch * (1.0 / dist), overlap, p.radius[i] - 0.5 * overlap,
                        p.radius[j] - 0.5 * overlap};
}

// `velocity_gradient` is the cell's velocity gradient, or null when the cell does not deform.
inline contact::ContactKinematics pair_kinematics(
    const ParticleStore& p, std::uint32_t i, std::uint32_t j, const PairGeometry& g,
    const boundary::VelocityGradient* velocity_gradient, double time_step) {
    const Vec3 wi = p.angular_velocity[i], wj = p.angular_velocity[j];
    if (g.offset) {  // the contact points' velocities about the levers (ellipse_frames.hpp)
        const Vec3 affine = velocity_gradient ? velocity_gradient->velocity(g.branch) : Vec3{};
        const Vec3 v_rel =
            p.velocity[i] + cross(wi, g.lever_i) - p.velocity[j] - cross(wj, g.lever_j) - affine;
        const double ri = p.radius[i], rj = p.radius[j], mi = p.mass(i), mj = p.mass(j);
        const Vec3 frame_change =
            time_step > 0.0 ? ellipse_pair_frame_change(p, i, j, p.position[i] + g.branch, affine,
                                                        g.normal, v_rel, time_step)
                            : Vec3{};
        return {g.normal, g.overlap, ri * rj / (ri + rj), mi * mj / (mi + mj), v_rel, time_step,
                frame_change, ri, rj};
    }
    const Vec3 spin_lever = wi * g.arm_i + wj * g.arm_j;
    Vec3 centre_approach = p.velocity[i] - p.velocity[j];
    Vec3 v_rel = centre_approach + cross(spin_lever, g.normal);
    if (velocity_gradient) {  // j moves by L l relative to i in the affine field
        const Vec3 affine = velocity_gradient->velocity(g.branch);
        v_rel -= affine;
        centre_approach -= affine;
    }
    const double ri = p.radius[i], rj = p.radius[j], mi = p.mass(i), mj = p.mass(j);
    return {g.normal, g.overlap, ri * rj / (ri + rj), mi * mj / (mi + mj), v_rel, time_step,
            contact::start_frame_velocity_change(g.normal, 1.0 / std::sqrt(norm2(g.branch)),
                                                 centre_approach, spin_lever, wi + wj, v_rel,
                                                 time_step),
            ri, rj};
}

}  // namespace grainlab::engine
