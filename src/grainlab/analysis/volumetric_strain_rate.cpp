#include "grainlab/analysis/volumetric_strain_rate.hpp"

#include "grainlab/analysis/moving_average.hpp"

namespace grainlab::analysis {

VolumetricStrainRate volumetric_strain_rate(const TriaxialSeries& series,
                                            std::size_t smoothing_half_width) {
    series.require(series.volumetric_strain, "volumetric_strain");
    const std::size_t n = series.size();
    VolumetricStrainRate out;
    if (n < 2) return out;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? i : i + 1;
        const double d_axial = series.axial_strain[hi] - series.axial_strain[lo];
        if (d_axial == 0.0) continue;
        out.rate.push_back((series.volumetric_strain[hi] - series.volumetric_strain[lo]) / d_axial);
        out.at.push_back(i);
    }
    if (out.rate.empty()) return out;
    const std::size_t h = smoothing_half_width;
    out.last = out.rate.size() - 1;
    if (h > 0) {
        out.rate = moving_average(out.rate, h);
        if (out.rate.size() > 2 * h) {
            out.first = h;
            out.last = out.rate.size() - 1 - h;
        }
    }
    return out;
}

}  // namespace grainlab::analysis
