#include "grainlab/analysis/initial_modulus.hpp"

#include <algorithm>
#include <vector>

#include "grainlab/analysis/linear_fit.hpp"

namespace grainlab::analysis {

std::optional<InitialModulus> initial_young_modulus(const TriaxialSeries& series,
                                                    double peak_axial_strain) {
    series.require(series.q, "q");
    InitialModulus out;
    out.strain_range = std::min(initial_modulus_strain, 0.5 * peak_axial_strain);
    std::vector<double> strain, stress;
    for (std::size_t i = 0; i < series.size(); ++i) {
        const double e = series.axial_strain[i] - series.axial_strain[0];
        if (e > out.strain_range) break;
        strain.push_back(e);
        stress.push_back(series.q[i] - series.q[0]);
    }
    out.samples = strain.size();
    if (out.samples < initial_modulus_samples) return std::nullopt;
    if (*std::max_element(strain.begin(), strain.end()) ==
        *std::min_element(strain.begin(), strain.end()))
        return std::nullopt;
    out.young_modulus = fit_line(strain, stress).slope;
    return out;
}

}  // namespace grainlab::analysis
