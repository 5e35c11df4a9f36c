#pragma once
// Peak strength of a triaxial compression test: the peak deviator stress, the axial strain
// at which it occurs, and the peak friction angle from the largest principal stress ratio
// (paper 001, eq 2). And the test for a peak followed by softening (dense samples).
#include <cstddef>
#include <optional>
#include <span>

#include "grainlab/analysis/triaxial_series.hpp"

namespace grainlab::analysis {

struct PeakStrength {
    double deviator_stress = 0.0;  // q_peak = max q
    double axial_strain = 0.0;     // eps_a at q_peak
    std::size_t index = 0;         // sample of q_peak (the first, if repeated)
    double principal_ratio = 0.0;  // R = max sigma1 / sigma3
    double friction_angle = 0.0;   // phi_peak: sin phi = (R - 1) / (R + 1), radians
};

// Reads axial_strain, q, sigma1, sigma3. sigma3 must stay positive.
PeakStrength peak_strength(const TriaxialSeries& series);

struct PeakDrop {
    std::size_t peak_index = 0;
    double peak = 0.0;           // q_peak
    double residual = 0.0;       // lowest q after the peak
    double relative_drop = 0.0;  // (q_peak - residual) / q_peak
};

// A peak followed by a drop: the largest value of `deviator` is followed, later in the
// series, by a value at least `min_relative_drop` * q_peak lower. Returns nothing for a
// hardening (or noisy but monotonic) curve. Smooth noisy data first (moving_average.hpp) or
// choose min_relative_drop above the noise.
std::optional<PeakDrop> detect_peak_then_drop(std::span<const double> deviator,
                                              double min_relative_drop);

}  // namespace grainlab::analysis
