#include "grainlab/analysis/dilatancy_angle.hpp"

#include <vector>

#include "grainlab/analysis/friction_angles.hpp"
#include "grainlab/analysis/moving_average.hpp"

namespace grainlab::analysis {

std::optional<DilatancyAngle> steepest_dilatancy_angle(const TriaxialSeries& series,
                                                       std::size_t smoothing_half_width) {
    series.require(series.volumetric_strain, "volumetric_strain");
    const std::size_t n = series.size();
    if (n < 2) return std::nullopt;
    std::vector<double> rate;
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? i : i + 1;
        const double d_axial = series.axial_strain[hi] - series.axial_strain[lo];
        if (d_axial == 0.0) continue;
        rate.push_back((series.volumetric_strain[hi] - series.volumetric_strain[lo]) / d_axial);
        at.push_back(i);
    }
    if (rate.empty()) return std::nullopt;
    // Only rates averaged over the full window compete: near the ends the window shrinks and
    // the noise it should remove would decide the minimum. A series shorter than one window
    // keeps all its (partly smoothed) rates.
    const std::size_t h = smoothing_half_width;
    std::size_t first = 0, last = rate.size() - 1;
    if (h > 0) {
        rate = moving_average(rate, h);
        if (rate.size() > 2 * h) {
            first = h;
            last = rate.size() - 1 - h;
        }
    }
    std::size_t best = first;
    for (std::size_t k = first + 1; k <= last; ++k)
        if (rate[k] < rate[best]) best = k;
    DilatancyAngle psi;
    psi.rate = rate[best];
    psi.angle = dilatancy_angle_from_rate(psi.rate);  // paper 001, eq 3
    psi.index = at[best];
    psi.axial_strain = series.axial_strain[psi.index];
    return psi;
}

}  // namespace grainlab::analysis
