#pragma once
// Inertia number of a sheared granular sample (GDR MiDi 2004; paper 002 uses it to show its
// triaxial tests are quasi-static):
//
//     I = strain_rate d50 sqrt(rho / p')
//
// the ratio of the time a grain takes to rearrange under the confining pressure,
// d50 sqrt(rho / p'), to the time of the imposed deformation, 1 / strain_rate. I below about
// 1e-3 is the quasi-static regime, where results do not depend on the loading rate.
#include <cmath>
#include <limits>

namespace grainlab::analysis {

// Below it a test is taken as quasi-static (GDR MiDi 2004).
inline constexpr double quasi_static_inertia_number = 1e-3;

// strain_rate in 1/s (its sign is ignored), d50 in m, rho in kg/m3, p' in Pa. 0 when the
// sample does not deform; infinite when it deforms without a positive mean stress (nothing
// confines the grains).
inline double inertia_number(double strain_rate, double d50, double density, double mean_stress) {
    const double rate = std::abs(strain_rate);
    if (rate == 0.0) return 0.0;
    if (!(mean_stress > 0.0)) return std::numeric_limits<double>::infinity();
    return rate * d50 * std::sqrt(density / mean_stress);
}

}  // namespace grainlab::analysis
