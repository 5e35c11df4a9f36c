#pragma once
// The generalised force conjugate to a particle's radius: S_i = dE_sn/dr_i, the change of the
// normal strain energy of i's contacts per unit growth of r_i with the centres held fixed.
// Radius growth books its strain work as sum_i S_i dr_i (engine/radius_growth.hpp).
//
// A law's E_sn is proportional to alpha^a R*^b (its strain_overlap_exponent a and
// strain_radius_exponent b: 2 and 0 for the linear spring, 5/2 and 1/2 for Hertz). Growing
// r_i by dr_i at fixed centres grows the overlap alpha = ri + rj - |xj - xi| by dr_i and
// R* = ri rj / (ri + rj) by (R*/ri)^2 dr_i (by dr_i for a wall, R* = ri), so
//   dE_sn/dr_i = a E_sn / alpha + b E_sn R* / ri^2.
// The elastic force a E_sn / alpha excludes the dashpot, which growth does not drive.
namespace grainlab::engine {

template <class Law>
double strain_radius_derivative(double strain_energy, double overlap, double effective_radius,
                                double radius) {
    return Law::strain_overlap_exponent * strain_energy / overlap +
           Law::strain_radius_exponent * strain_energy * effective_radius / (radius * radius);
}

}  // namespace grainlab::engine
