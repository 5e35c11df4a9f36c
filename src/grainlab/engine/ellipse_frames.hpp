#pragma once
// The start-frame term of an ellipse's contact (contact/start_frame.hpp, where it is written
// for spheres): the old frame's tangential contact-point velocity less the new frame's, in
// the new plane, so that the spring books the mean of the two frames' displacements and the
// ledger's error stays of second order when a contact rolls. The old frame is the contact as
// it was one drift back: each body moved back by its velocity (j's image by the cell's
// affine velocity too) and turned back by its spin, the contact found again from the present
// normal (a warm start: one Newton refinement). Any first-order reconstruction serves.
#include <cmath>

#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/contact/ellipse_geometry.hpp"
#include "grainlab/core/particles.hpp"

namespace grainlab::engine {

// `u` less its part along the unit `n`.
inline Vec3 in_plane_of(const Vec3& n, const Vec3& u) { return u - n * dot(n, u); }

inline contact::Ellipse ellipse_one_drift_back(const ParticleStore& p, std::uint32_t i,
                                               const Vec3& centre, const Vec3& velocity,
                                               double time_step) {
    return {centre - velocity * time_step, p.radius[i], p.semi_minor[i],
            p.orientation[i] - p.angular_velocity[i].z * time_step};
}

// A pair: `centre_j` is j's image, `affine` the cell's velocity of it relative to i,
// `normal` and `relative_velocity` the present frame's (velocity of i's contact point less
// j's, the affine part removed). Zero when the two did not touch a drift back (a new contact
// has no spring to carry over).
inline Vec3 ellipse_pair_frame_change(const ParticleStore& p, std::uint32_t i, std::uint32_t j,
                                      const Vec3& centre_j, const Vec3& affine, const Vec3& normal,
                                      const Vec3& relative_velocity, double time_step) {
    const contact::Ellipse old_i =
        ellipse_one_drift_back(p, i, p.position[i], p.velocity[i], time_step);
    const contact::Ellipse old_j =
        ellipse_one_drift_back(p, j, centre_j, p.velocity[j] + affine, time_step);
    const auto old = contact::ellipse_contact(old_i, old_j, std::atan2(normal.y, normal.x));
    if (!old) return {};
    const Vec3 v_old = p.velocity[i] + cross(p.angular_velocity[i], old->point - old_i.center) -
                       p.velocity[j] - cross(p.angular_velocity[j], old->point - old_j.center) -
                       affine;
    return in_plane_of(normal, in_plane_of(old->normal, v_old) - relative_velocity);
}

// An ellipse against a plane wall moving at `surface_velocity`: the normal stays, the lever to
// the contact point turns with the body (`lever` the present one).
inline Vec3 ellipse_wall_frame_change(const ParticleStore& p, std::uint32_t i,
                                      const boundary::PlaneWall& wall, const Vec3& lever,
                                      double time_step) {
    const Vec3 towards_wall = wall.normal * -1.0;
    const contact::Ellipse old =
        ellipse_one_drift_back(p, i, p.position[i], p.velocity[i] - wall.velocity, time_step);
    const double overlap = contact::support_distance(old, towards_wall) - wall.distance(old.center);
    const Vec3 old_lever =
        contact::support_point(old, towards_wall) - towards_wall * (0.5 * overlap) - old.center;
    return in_plane_of(towards_wall, cross(p.angular_velocity[i], old_lever - lever));
}

// An ellipse against a feature of a 2D outline (a segment or a fixed disc) that translates at
// the wall's velocity: the contact found again one drift back, the ellipse moved back relative
// to the wall; `normal` and `relative_velocity` the present frame's, as for a pair (a fixed
// disc warm-started from the present normal; a segment's contact is found cold).
inline Vec3 ellipse_outline_frame_change(const ParticleStore& p, std::uint32_t i,
                                         const boundary::MeshWall& wall, std::uint32_t feature,
                                         const Vec3& normal, const Vec3& relative_velocity,
                                         double time_step) {
    const boundary::PlanarOutline* outline = wall.outline();
    if (!outline) return {};
    const contact::Ellipse old =
        ellipse_one_drift_back(p, i, p.position[i], p.velocity[i] - wall.velocity, time_step);
    const auto found =
        outline->ellipse_feature_contact(old, feature, std::atan2(normal.y, normal.x));
    if (!found) return {};
    const Vec3 v_old =
        p.velocity[i] + cross(p.angular_velocity[i], found->point - old.center) - wall.velocity;
    return in_plane_of(normal, in_plane_of(found->normal, v_old) - relative_velocity);
}

}  // namespace grainlab::engine
