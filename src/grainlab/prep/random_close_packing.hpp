#pragma once
// The densest random packing a set of spheres reaches: the solid fraction of random close
// packing as a function of the polydispersity and skewness of the radii (Desmond & Weeks
// 2014, Phys. Rev. E 90, 022204):
//   phi_RCP = phi*_RCP + c1 delta + c2 S delta^2,
// phi*_RCP = 0.634 (equal spheres), c1 = 0.0658, c2 = 0.0857, with delta = sigma_r / <r>
// and S = <(r - <r>)^3> / sigma_r^3. A growth to a porosity below 1 - phi_RCP would have to
// force the grains into one another (lab/growth_stage.hpp refuses it). Walls only loosen a
// packing (the layers along them are less dense), so the bound holds in a container too.
#include <span>

namespace grainlab::prep {

double random_close_packing_fraction(std::span<const double> radii);

}  // namespace grainlab::prep
