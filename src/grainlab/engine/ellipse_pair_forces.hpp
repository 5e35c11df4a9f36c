#pragma once
// The force loop's path for a touching pair of a 2D ellipse sample (docs/theory/
// two-dimensions.md, "Ellipses"): the geometry of contact/ellipse_geometry.hpp through
// touching_pair, the law in its scalar form, and the booking a batch lane gets
// (contact_forces.hpp), with the lever arms from each centre to the contact point for the
// torques, the dashpot's moments and its power. The normal force acts off the line of centres,
// so it turns the bodies too; the ledger books it as it books any contact force.
#include <vector>

#include "grainlab/boundary/velocity_gradient.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/engine/contact_onset.hpp"
#include "grainlab/engine/contact_tally.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/engine/pair_kinematics.hpp"

namespace grainlab::engine {

// The contact points' velocity difference from the spins of a pair that has come apart, at
// the bodies' support points along the line of centres `n` (their nearest points, to first
// order in the gap), for its last drift's release booking (wall_set.hpp, release_work).
inline Vec3 ellipse_release_turning(const ParticleStore& p, std::uint32_t i, std::uint32_t j,
                                    const Vec3& centre_j, const Vec3& n) {
    const Vec3 lever_i = contact::support_point(ellipse_of(p, i, p.position[i]), n) - p.position[i];
    const Vec3 lever_j = contact::support_point(ellipse_of(p, j, centre_j), n * -1.0) - centre_j;
    return cross(p.angular_velocity[i], lever_i) - cross(p.angular_velocity[j], lever_j);
}

template <bool Stress, bool Observe, class Law>
void book_ellipse_pair(const typename Law::PairParams& params, ParticleStore& p, std::uint32_t i,
                       std::uint32_t j, const PairGeometry& g, contact::ContactHistory& history,
                       const boundary::VelocityGradient* velocity_gradient, double time_step,
                       ContactTally& tally, double* friction_total, DashpotSums* dashpots,
                       std::vector<std::uint8_t>* contact_count,
                       std::vector<ContactOnset>* onsets = nullptr, bool starts = false) {
    const contact::ContactKinematics kin =
        pair_kinematics(p, i, j, g, velocity_gradient, time_step);
    const contact::ContactResponse r = Law::evaluate(params, kin, history);
    // A contact that started this step or, at the contact points' present rate, would open
    // within two steps: kept for its onset force (contact_onset.hpp), at the contact point.
    if (onsets &&
        (starts || g.overlap + 2.0 * time_step * dot(g.normal, kin.relative_velocity) < 0.0)) {
        ContactOnset& c = onsets->emplace_back();
        c.i = i;
        c.j = j;
        c.normal = g.normal;
        c.branch = g.branch;
        c.other_velocity = velocity_gradient ? velocity_gradient->velocity(g.branch) : Vec3{};
        c.overlap = g.overlap;
        c.elastic_force = Law::strain_overlap_exponent * r.normal_strain_energy / g.overlap;
        c.starts = starts;
        c.ellipse = {EllipseOnset::Kind::pair, g.lever_i, g.lever_j,
                     std::atan2(g.normal.y, g.normal.x), {}, 0.0};
    }
    const Vec3 force = r.force_on_i;
    p.force[i] += force;
    p.force[j] -= force;
    p.torque[i] += cross(g.lever_i, force);
    p.torque[j] -= cross(g.lever_j, force);
    if (dashpots) {
        const Vec3 d = r.dashpot_on_i;
        Vec3f f, moment_i, moment_j;  // in single precision, as a lane keeps them
        f += d;
        moment_i += cross(g.lever_i, d);
        moment_j -= cross(g.lever_j, d);
        dashpots->add_pair(i, j, f, moment_i, moment_j);
        // The power on the contact points' relative motion, as a lane books it (without the
        // cell's affine part: the kicks see the bodies' own velocities).
        const Vec3 v_points = p.velocity[i] + cross(p.angular_velocity[i], g.lever_i) -
                              p.velocity[j] - cross(p.angular_velocity[j], g.lever_j);
        tally.dashpot_power += dot(d, v_points);
    }
    tally.strain_normal += r.normal_strain_energy;
    tally.strain_tangential += history.tangential_strain_energy;
    tally.friction_step += r.friction_step;
    tally.stiffness_work += r.stiffness_work;
    if (friction_total) *friction_total += r.friction_step;
    tally.note_overlap(g.overlap, std::min(p.semi_minor[i], p.semi_minor[j]), i, j, false);
    if constexpr (Stress) tally.add_pair_stress(-force, g.branch, g.normal, r.normal_stiffness);
    if constexpr (Observe)
        tally.add_pair_observation(r.sliding, r.normal_force, i, j, *contact_count);
}

}  // namespace grainlab::engine
