#include "grainlab/analysis/dilatancy_angle.hpp"

#include "grainlab/analysis/friction_angles.hpp"
#include "grainlab/analysis/volumetric_strain_rate.hpp"

namespace grainlab::analysis {

std::optional<DilatancyAngle> steepest_dilatancy_angle(const TriaxialSeries& series,
                                                       std::size_t smoothing_half_width) {
    const VolumetricStrainRate r = volumetric_strain_rate(series, smoothing_half_width);
    if (r.empty()) return std::nullopt;
    std::size_t best = r.first;
    for (std::size_t k = r.first + 1; k <= r.last; ++k)
        if (r.rate[k] < r.rate[best]) best = k;
    DilatancyAngle psi;
    psi.rate = r.rate[best];
    psi.angle = dilatancy_angle_from_rate(psi.rate);  // paper 001, eq 3
    psi.index = r.at[best];
    psi.axial_strain = series.axial_strain[psi.index];
    return psi;
}

}  // namespace grainlab::analysis
