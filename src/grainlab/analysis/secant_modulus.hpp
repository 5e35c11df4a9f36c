#pragma once
// E50 and nu50 of a triaxial compression test (paper 001: "the elastic parameters E50 and
// nu50 [are determined] like in triaxial tests"). With q_0 and eps_a0 the first sample (the
// start of the shear) and q_50 = q_0 + (q_peak - q_0) / 2,
//
//     E50  = (q_50 - q_0) / (eps_a50 - eps_a0)                 (paper 001, eq 1, secant form)
//     nu50 = -(eps_r50 - eps_r0) / (eps_a50 - eps_a0),  eps_r = (eps_v - eps_a) / 2
//
// where eps_a50 is where q first reaches q_50 on the way to the peak, interpolated linearly
// between samples. Compression positive: a sample that bulges has eps_r < 0 and nu50 > 0.
#include <optional>

#include "grainlab/analysis/triaxial_series.hpp"

namespace grainlab::analysis {

struct SecantModulus {
    double young_modulus = 0.0;    // E50, Pa
    double poisson_ratio = 0.0;    // nu50
    double axial_strain = 0.0;     // eps_a50
    double deviator_stress = 0.0;  // q_50
};

// Reads axial_strain, volumetric_strain, q. Nothing when q never rises above q_0 or the
// axial strain has not changed by the time q_50 is reached.
std::optional<SecantModulus> secant_modulus_at_half_peak(const TriaxialSeries& series);

}  // namespace grainlab::analysis
