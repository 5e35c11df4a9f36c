#include "grainlab/analysis/elastic_moduli.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "grainlab/analysis/linear_fit.hpp"

namespace grainlab::analysis {

double shear_modulus_from_probe(std::span<const double> deviator_stress,
                                std::span<const double> deviatoric_strain, bool planar) {
    // Paper 002: G = slope / 3. In the plane q = s1 - s2 = 2 G (eps_1 - eps_2) = 4 G eps_q.
    return fit_line(deviatoric_strain, deviator_stress).slope / (planar ? 4.0 : 3.0);
}

std::optional<SwellingLine> swelling_line_from_unloading(std::span<const double> mean_stress,
                                                         std::span<const double> void_ratio) {
    if (mean_stress.size() != void_ratio.size())
        throw std::invalid_argument("swelling line: p' and e differ in length");
    if (mean_stress.empty()) return std::nullopt;
    const auto top = static_cast<std::size_t>(
        std::max_element(mean_stress.begin(), mean_stress.end()) - mean_stress.begin());
    std::vector<double> log_p, e;
    for (std::size_t i = top; i < mean_stress.size(); ++i) {
        if (i > top && mean_stress[i] >= mean_stress[i - 1]) break;  // reloading starts
        if (!(mean_stress[i] > 0.0)) break;
        log_p.push_back(std::log(mean_stress[i]));
        e.push_back(void_ratio[i]);
    }
    if (log_p.size() < 2) return std::nullopt;
    const LineFit fit = fit_line(log_p, e);
    return SwellingLine{-fit.slope, fit.r_squared, log_p.size()};
}

}  // namespace grainlab::analysis
