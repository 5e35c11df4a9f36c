#pragma once
// The rate of volume change of an axial test, r = d eps_v / d eps_a (compression positive:
// r < 0 while the sample dilates), sample by sample: the central difference of the two
// neighbours (one-sided at the ends), optionally smoothed with the centred moving average of
// moving_average.hpp, since the raw DEM rate is noisy. The dilatancy angle (dilatancy_angle.hpp)
// and paper 003's rates of dilation (dilation_rates.hpp) read it.
#include <cstddef>
#include <vector>

#include "grainlab/analysis/triaxial_series.hpp"

namespace grainlab::analysis {

struct VolumetricStrainRate {
    std::vector<double> rate;     // r, one per sample where eps_a changes between neighbours
    std::vector<std::size_t> at;  // the sample of each rate
    // With smoothing, the rates averaged over a full window (h samples on either side) are
    // rate[first..last]; near the ends the window shrinks and the noise it should remove
    // would decide an extreme. A series shorter than one window keeps all its rates.
    std::size_t first = 0, last = 0;

    bool empty() const { return rate.empty(); }
};

// Reads axial_strain, volumetric_strain. `smoothing_half_width` samples each side (0: none).
VolumetricStrainRate volumetric_strain_rate(const TriaxialSeries& series,
                                            std::size_t smoothing_half_width);

}  // namespace grainlab::analysis
