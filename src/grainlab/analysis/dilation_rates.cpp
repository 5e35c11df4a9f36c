#include "grainlab/analysis/dilation_rates.hpp"

#include <algorithm>

#include "grainlab/analysis/volumetric_strain_rate.hpp"

namespace grainlab::analysis {

std::optional<DilationRates> dilation_rates(const TriaxialSeries& series, std::size_t peak_index,
                                            std::size_t smoothing_half_width) {
    const VolumetricStrainRate r = volumetric_strain_rate(series, smoothing_half_width);
    if (r.empty()) return std::nullopt;
    // The first rate at or after the peak, held within the rates of a full window.
    const auto after = std::lower_bound(r.at.begin(), r.at.end(), peak_index);
    const std::size_t k =
        std::clamp(static_cast<std::size_t>(after - r.at.begin()), r.first, r.last);
    DilationRates d;
    d.at_peak = -r.rate[k];
    d.maximum = -*std::min_element(r.rate.begin() + r.first, r.rate.begin() + r.last + 1);
    d.at_end = -r.rate[r.last];
    return d;
}

}  // namespace grainlab::analysis
