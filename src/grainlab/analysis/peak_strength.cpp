#include "grainlab/analysis/peak_strength.hpp"

#include <algorithm>
#include <stdexcept>

#include "grainlab/analysis/friction_angles.hpp"

namespace grainlab::analysis {

PeakStrength peak_strength(const TriaxialSeries& series) {
    series.require(series.q, "q");
    series.require(series.sigma1, "sigma1");
    series.require(series.sigma3, "sigma3");
    PeakStrength peak;
    const auto q_max = std::max_element(series.q.begin(), series.q.end());
    peak.index = static_cast<std::size_t>(q_max - series.q.begin());
    peak.deviator_stress = *q_max;
    peak.axial_strain = series.axial_strain[peak.index];
    peak.principal_ratio = 0.0;
    for (std::size_t i = 0; i < series.size(); ++i) {
        if (!(series.sigma3[i] > 0.0))
            throw std::invalid_argument("peak friction angle: sigma3 must be positive");
        peak.principal_ratio = std::max(peak.principal_ratio, series.sigma1[i] / series.sigma3[i]);
    }
    peak.friction_angle = friction_angle_from_principal_ratio(peak.principal_ratio);  // eq 2
    return peak;
}

std::optional<PeakDrop> detect_peak_then_drop(std::span<const double> deviator,
                                              double min_relative_drop) {
    if (deviator.empty()) return std::nullopt;
    const auto top = std::max_element(deviator.begin(), deviator.end());
    if (!(*top > 0.0)) return std::nullopt;
    PeakDrop drop;
    drop.peak_index = static_cast<std::size_t>(top - deviator.begin());
    drop.peak = *top;
    drop.residual = *std::min_element(top, deviator.end());
    drop.relative_drop = (drop.peak - drop.residual) / drop.peak;
    if (drop.relative_drop < min_relative_drop || drop.relative_drop == 0.0) return std::nullopt;
    return drop;
}

}  // namespace grainlab::analysis
