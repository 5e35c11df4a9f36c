#include "grainlab/analysis/secant_modulus.hpp"

#include <algorithm>

namespace grainlab::analysis {

std::optional<SecantModulus> secant_modulus_at_half_peak(const TriaxialSeries& series) {
    series.require(series.q, "q");
    series.require(series.volumetric_strain, "volumetric_strain");
    const auto& q = series.q;
    const auto peak = static_cast<std::size_t>(std::max_element(q.begin(), q.end()) - q.begin());
    const double q0 = q[0];
    if (!(q[peak] > q0)) return std::nullopt;
    const double q50 = q0 + 0.5 * (q[peak] - q0);
    // The first crossing of q_50 lies in (i - 1, i] for the first i with q_i >= q_50.
    std::size_t i = 1;
    while (q[i] < q50) ++i;
    const double t = (q50 - q[i - 1]) / (q[i] - q[i - 1]);
    const double eps_a = interpolate(series.axial_strain, i - 1, t);
    const double eps_v = interpolate(series.volumetric_strain, i - 1, t);
    const double d_axial = eps_a - series.axial_strain[0];
    if (d_axial == 0.0) return std::nullopt;
    const bool planar = series.planar;
    const double d_radial =
        radial_strain(eps_a, eps_v, planar) -
        radial_strain(series.axial_strain[0], series.volumetric_strain[0], planar);
    SecantModulus m;
    m.young_modulus = (q50 - q0) / d_axial;
    m.poisson_ratio = -d_radial / d_axial;
    m.axial_strain = eps_a;
    m.deviator_stress = q50;
    return m;
}

}  // namespace grainlab::analysis
