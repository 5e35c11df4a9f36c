#pragma once
// Plastic dilatancy and the dissipation rate it implies (paper 002, Fig 14):
//
//     D^p = d eps_v^p / d eps_q^p               plastic dilatancy (compression positive:
//                                               D^p > 0 contracts, D^p < 0 dilates)
//     D^p = M - eta                             Cam Clay flow rule
//     D^p + eta                                 dimensionless plastic dissipation rate
//                                               (Jefferies & Been 2006): plastic work per
//                                               unit p' and unit plastic distortion
//
// Paper 002 smooths the incremental strains with a moving-average filter before forming the
// ratio; dilatancy_series does the same with moving_average.hpp.
#include <cstddef>
#include <span>
#include <vector>

#include "grainlab/analysis/strain_split.hpp"

namespace grainlab::analysis {

// NaN where d eps_q^p = 0 (the ratio is undefined, e.g. on an isotropic path).
double plastic_dilatancy(const StrainIncrement& plastic);

inline double cam_clay_flow_rule(double stress_ratio, double critical_ratio) {
    return critical_ratio - stress_ratio;
}

inline double plastic_dissipation_rate(double plastic_dilatancy, double stress_ratio) {
    return plastic_dilatancy + stress_ratio;
}

struct DilatancyPoint {
    double stress_ratio = 0.0;      // eta = q / p' of the increment
    double dilatancy = 0.0;         // D^p from the smoothed plastic increments
    double flow_rule = 0.0;         // M - eta
    double dissipation_rate = 0.0;  // D^p + eta
};

// One point per increment; `smoothing_half_width` increments each side (0: raw increments).
std::vector<DilatancyPoint> dilatancy_series(std::span<const PathIncrement> increments,
                                             double critical_ratio,
                                             std::size_t smoothing_half_width);

}  // namespace grainlab::analysis
