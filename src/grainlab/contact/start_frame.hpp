#pragma once
// The tangential displacement of a step as the kicks see it. The force a contact applies at
// step n acts in the half kicks on either side of x_n through that step's normal n_n and
// lever arms (r - alpha/2) n_n; the spring is updated at step n+1 with the next normal and
// arms. Taking the step's displacement in the new frame alone books
//   -1/2 (R F_n + F_n+1) . P_n+1 D_new   against the kicks'   -1/2 (F_n . D_old + F_n+1 . D_new),
// (R: the rotation of the stored force into the new plane; D: the contact points' relative
// displacement over the drift with the old or the new normal and arms), which differ by
// O(dt^2) per step whenever the contact rolls or turns: an energy error of first order in
// dt. With the mean of the two frames' tangential displacements, both brought into the new
// plane, d = 1/2 (R P_n D_old + P_n+1 D_new), the difference is
//   1/4 (R F_n - F_n+1) . (D_new - R D_old) = O(kt d) O(dt^2) = O(dt^3)
// per step, and the ledger's error stays of second order (docs/theory/energy-ledger.md,
// "The spring's two frames").
#include "grainlab/core/vec3.hpp"

namespace grainlab::contact {

// The old frame's tangential contact-point velocity less the new frame's, in the new plane,
// to first order in dt (which leaves O(dt^3) per step in the energy), from the normal's
// change over the drift, n_old = n + normal_change (in the plane), and the overlap's growth
// rate `closing`: the arms were r - alpha_old / 2 = a + dt closing / 2. The change is then
//   P[(spin_sum dt closing / 2) x n + spin_lever x normal_change] - normal_change (n . v_rel),
// and with normal_change in the plane P(s x dn) = (s . n)(n x dn): one cross product.
// `spin_lever` is w_i a_i + w_j a_j with the new arms, `spin_sum` w_i + w_j, and
// `relative_velocity` the new frame's v_rel.
[[gnu::always_inline]] inline Vec3 frame_velocity_change(const Vec3& normal,
                                                         const Vec3& normal_change,
                                                         double closing, const Vec3& spin_lever,
                                                         const Vec3& spin_sum,
                                                         const Vec3& relative_velocity,
                                                         double time_step) {
    const Vec3 turn =
        normal_change * dot(spin_lever, normal) - spin_sum * (0.5 * time_step * closing);
    return cross(normal, turn) - normal_change * dot(relative_velocity, normal);
}

// Two bodies. The old frame is reconstructed from the drift: the branch was l - dt c,
// c = d(x_j - x_i)/dt the centres' relative velocity with the affine part, so the normal was
// n - dt P c / |l| and the overlap alpha + dt n . c (`inverse_distance` is 1 / |l|,
// `centre_approach` = v_i - v_j less the affine velocity = -c).
[[gnu::always_inline]] inline Vec3 start_frame_velocity_change(const Vec3& normal,
                                                               double inverse_distance,
                                                               const Vec3& centre_approach,
                                                               const Vec3& spin_lever,
                                                               const Vec3& spin_sum,
                                                               const Vec3& relative_velocity,
                                                               double time_step) {
    const double closing = dot(centre_approach, normal);  // -n . c, the overlap's growth rate
    const Vec3 normal_change =
        (centre_approach - normal * closing) * (time_step * inverse_distance);
    return frame_velocity_change(normal, normal_change, closing, spin_lever, spin_sum,
                                 relative_velocity, time_step);
}

// A body against a wall (boundary/wall_motion.hpp, WallContactPoint): `centre_approach` is
// v_i less the wall surface's velocity; the normal turns as the centre moves by
// `curvature` (1/m, signed) times the motion's part across the normal and, for a cylinder
// or an edge, across the `curvature_axis` along which it does not turn. A plane or a facet
// has curvature 0: only the arm changes with the overlap.
[[gnu::always_inline]] inline Vec3 wall_start_frame_velocity_change(
    const Vec3& normal, double curvature, const Vec3& curvature_axis,
    const Vec3& centre_approach, const Vec3& spin, double arm, const Vec3& relative_velocity,
    double time_step) {
    const double closing = dot(centre_approach, normal);
    const Vec3 across = centre_approach - normal * closing -
                        curvature_axis * dot(curvature_axis, centre_approach);
    return frame_velocity_change(normal, across * (time_step * curvature), closing, spin * arm,
                                 spin, relative_velocity, time_step);
}

}  // namespace grainlab::contact
