#pragma once
// Work equations of critical-state models evaluated on a sampled triaxial path (paper 002,
// eqs 6-7 and 15-26). Per increment, per unit volume (J/m^3), with p', q at the increment,
// eta = q / p' and M the critical-state stress ratio:
//
//     input            dW     = q d eps_q + p' d eps_v                          (15; 6 + 7)
//     plastic          dW^p   = q d eps_q^p + p' d eps_v^p                      (16)
//     Cam Clay         dW^p   = M p' d eps_q^p                                  (17)
//     ... total shear  dW^p   = M p' d eps_q                 (irreversible shear strains)
//     Modified CC      dW^p   = p' sqrt((M d eps_q^p)^2 + (d eps_v^p)^2)        (18)
//     free energy      dPsi2  = p'_c / 2 d eps_v^p                              (23)
//     dissipation      dPhi   = p'_c / 2 sqrt((M d eps_q^p)^2 + (d eps_v^p)^2)  (24)
//     thermodynamic    dW^p   = dPsi2 + dPhi                                    (25)
//     with             p'_c   = p' (M^2 + eta^2) / M^2                          (26)
//
// (Eq 17 prints d eps_a^p; the Cam Clay work equation is in d eps_q^p.) dPhi equals the
// Modified Cam Clay increment times (M^2 + eta^2) / (2 M^2): the two coincide at critical
// state, where eta = M and d eps_v^p = 0 also make dPsi2 vanish. Accumulated totals multiply
// each increment by the sample volume (eqs 12-14) and are then in J.
#include <span>
#include <vector>

#include "grainlab/analysis/strain_split.hpp"

namespace grainlab::analysis {

struct WorkTerms {
    double input = 0.0;                 // eq 15
    double distortional = 0.0;          // eq 6
    double volumetric = 0.0;            // eq 7
    double plastic = 0.0;               // eq 16
    double cam_clay = 0.0;              // eq 17
    double cam_clay_total_shear = 0.0;  // eq 17 with d eps_q
    double modified_cam_clay = 0.0;     // eq 18
    double free_energy = 0.0;           // dPsi2, eq 23
    double dissipation = 0.0;           // dPhi, eq 24
    double thermodynamic = 0.0;         // eq 25

    WorkTerms& operator+=(const WorkTerms& o);
    WorkTerms& operator*=(double s);
};

// Eq 26: mean normal consolidation pressure of the elliptical yield locus through (p', q).
double consolidation_pressure(double mean_stress, double deviator_stress, double critical_ratio);

// The work terms of one increment, per unit volume.
WorkTerms work_increment(double mean_stress, double deviator_stress, const StrainIncrement& total,
                         const StrainIncrement& plastic, double critical_ratio);

// Running totals over the increments, each increment times its volume (eqs 12-14): n + 1
// entries for n increments, the first all zero, so entry i lines up with path sample i.
std::vector<WorkTerms> cumulative_work(std::span<const PathIncrement> increments,
                                       double critical_ratio);

}  // namespace grainlab::analysis
