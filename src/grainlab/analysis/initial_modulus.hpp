#pragma once
// The initial Young's modulus of an axial compression test: the slope of the deviator stress
// against the axial strain over the initial part of the curve (paper 003, Table 6.2: "the
// initial linear portion of the stress-strain curves"; with sigma3 held, E / sigma3 is the
// slope of R = sigma1 / sigma3 that it tabulates),
//
//     E_i = least-squares slope of q - q_0 against eps_a over 0 <= eps_a <= eps_i,
//     eps_i = min(initial_modulus_strain, eps_a,peak / 2),
//
// the samples from the first one up to eps_i. The range's end is a fixed strain rather than
// a fitted "linear portion" so that the figure is reproducible; half the strain to the peak
// keeps the fit off the rounding of a sample that peaks early.
#include <cstddef>
#include <optional>

#include "grainlab/analysis/triaxial_series.hpp"

namespace grainlab::analysis {

inline constexpr double initial_modulus_strain = 0.005;
inline constexpr std::size_t initial_modulus_samples = 3;  // the fewest the fit takes

struct InitialModulus {
    double young_modulus = 0.0;  // E_i, Pa (in the plane N/m over the unit thickness)
    double strain_range = 0.0;   // eps_i
    std::size_t samples = 0;     // in the fit
};

// Reads axial_strain, q. Nothing when fewer than initial_modulus_samples samples lie in the
// range, or their axial strains do not differ.
std::optional<InitialModulus> initial_young_modulus(const TriaxialSeries& series,
                                                    double peak_axial_strain);

}  // namespace grainlab::analysis
