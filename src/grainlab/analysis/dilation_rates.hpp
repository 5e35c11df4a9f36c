#pragma once
// Paper 003's rates of dilation of a drained axial test (Table 6.4): the slope of the
// volumetric strain against the axial strain, positive while the sample dilates,
//
//     d = -d eps_v / d eps_a   (eps_v compression positive; d > 0 dilation, d < 0 contraction),
//
// read at failure (the sample of the peak), at its largest (the steepest dilation, the same
// point as the dilatancy angle's, dilatancy_angle.hpp) and at the end of the test (the last
// rate averaged over a full window). The rates are those of volumetric_strain_rate.hpp.
#include <cstddef>
#include <optional>

#include "grainlab/analysis/triaxial_series.hpp"

namespace grainlab::analysis {

struct DilationRates {
    double at_peak = 0.0;  // at the sample nearest `peak_index` that has a full window
    double maximum = 0.0;  // the largest (negative when the sample only contracts)
    double at_end = 0.0;
};

// Reads axial_strain, volumetric_strain. Nothing when eps_a never changes between neighbours.
std::optional<DilationRates> dilation_rates(const TriaxialSeries& series, std::size_t peak_index,
                                            std::size_t smoothing_half_width);

}  // namespace grainlab::analysis
