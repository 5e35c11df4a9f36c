#pragma once
// Dilatancy angle from the steepest dilation of a triaxial compression test (paper 001,
// eq 3):
//
//     d eps_v / d eps_a = -2 sin psi / (1 - sin psi)   =>   sin psi = -r / (2 - r),
//
// r = d eps_v / d eps_a at the point where it is most negative (eps_v falls fastest; compression
// positive), from the rates of volumetric_strain_rate.hpp; with smoothing, only rates averaged
// over a full window are searched. A sample that only contracts has r > 0 everywhere and gets
// psi < 0 at its least contractive point.
#include <cstddef>
#include <optional>

#include "grainlab/analysis/triaxial_series.hpp"

namespace grainlab::analysis {

struct DilatancyAngle {
    double angle = 0.0;         // psi, radians
    double rate = 0.0;          // r = d eps_v / d eps_a at the steepest dilation
    double axial_strain = 0.0;  // eps_a where it occurs
    std::size_t index = 0;
};

// Reads axial_strain, volumetric_strain. `smoothing_half_width` samples each side (0: none).
// Nothing when fewer than two samples or eps_a never changes between neighbours.
std::optional<DilatancyAngle> steepest_dilatancy_angle(const TriaxialSeries& series,
                                                       std::size_t smoothing_half_width);

}  // namespace grainlab::analysis
