#include "grainlab/analysis/earth_pressure_at_rest.hpp"

#include <algorithm>
#include <stdexcept>

#include "grainlab/analysis/friction_angles.hpp"

namespace grainlab::analysis {

std::optional<EarthPressureAtRest> earth_pressure_at_rest(std::span<const double> vertical_stress,
                                                          std::span<const double> horizontal_stress,
                                                          const VerticalStressRange& range) {
    if (vertical_stress.size() != horizontal_stress.size())
        throw std::invalid_argument("K0: vertical and horizontal stress differ in length");
    if (vertical_stress.empty()) return std::nullopt;
    const auto loading_end = static_cast<std::size_t>(
        std::max_element(vertical_stress.begin(), vertical_stress.end()) - vertical_stress.begin());
    double sum = 0.0;
    EarthPressureAtRest k;
    for (std::size_t i = 0; i <= loading_end; ++i) {
        const double sv = vertical_stress[i];
        if (!(sv > 0.0) || sv < range.min || sv > range.max) continue;
        sum += horizontal_stress[i] / sv;  // paper 003, eq 5.4
        ++k.samples;
    }
    if (k.samples == 0) return std::nullopt;
    k.k0 = sum / static_cast<double>(k.samples);
    k.friction_angle = jaky_friction_angle(k.k0);  // paper 003, eq 2.4
    return k;
}

}  // namespace grainlab::analysis
