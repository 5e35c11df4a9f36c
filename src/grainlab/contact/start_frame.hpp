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
// to first order in dt (which leaves O(dt^3) per step in the energy). The old frame is
// reconstructed from the drift: the branch was l - dt c, c = d(x_j - x_i)/dt the centres'
// relative velocity with the affine part, so the normal was n - dt P c / |l| and the overlap
// alpha + dt n . c (`inverse_distance` is 1 / |l|). `spin_lever` is w_i a_i + w_j a_j with
// the new arms r_i - alpha/2 and r_j - alpha/2, `spin_sum` w_i + w_j, `relative_velocity`
// the new frame's v_rel.
[[gnu::always_inline]] inline Vec3 start_frame_velocity_change(const Vec3& normal,
                                                               double inverse_distance,
                                                               const Vec3& centre_approach,
                                                               const Vec3& spin_lever,
                                                               const Vec3& spin_sum,
                                                               const Vec3& relative_velocity,
                                                               double time_step) {
    // centre_approach = v_i - v_j less the affine velocity: -c.
    const double closing = dot(centre_approach, normal);  // -n . c, the overlap's growth rate
    // n_old = n + normal_change (in the plane); the arms were r - alpha_old / 2 = a + dt
    // closing / 2. The old frame's velocity less the new one's, in the new plane, is then
    //   P[(spin_sum dt closing / 2) x n + spin_lever x normal_change] - normal_change (n . v_rel),
    // and with normal_change in the plane P(s x dn) = (s . n)(n x dn): one cross product.
    const Vec3 normal_change =
        (centre_approach - normal * closing) * (time_step * inverse_distance);
    const Vec3 turn =
        normal_change * dot(spin_lever, normal) - spin_sum * (0.5 * time_step * closing);
    return cross(normal, turn) - normal_change * dot(relative_velocity, normal);
}

}  // namespace grainlab::contact
