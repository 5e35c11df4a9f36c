#pragma once
// Steady (critical) state at the end of a triaxial test, and the critical-state stress ratio
// and friction angle measured there.
//
// The final window holds the samples with eps_a >= eps_a,end - window_axial_strain. Over it,
// least-squares lines are fitted to eta = q / p' and to eps_v against eps_a. The sample is at
// steady state when both fitted slopes are small:
//
//     |d eta / d eps_a| * window_axial_strain <= max_stress_ratio_change
//     |d eps_v / d eps_a|                    <= max_dilatancy_rate
//
// (critical state: shearing at constant stress ratio and constant volume; paper 002, Fig 3).
// Fitted slopes, not end-to-end differences, so that DEM noise about a flat trend passes.
// There M_cs = mean eta over the window and, for triaxial compression,
//
//     sin phi_cs = 3 M / (6 + M).
#include <cstddef>
#include <optional>

#include "grainlab/analysis/triaxial_series.hpp"

namespace grainlab::analysis {

struct SteadyStateCriteria {
    double window_axial_strain = 0.05;      // width of the final window in eps_a
    double max_stress_ratio_change = 0.02;  // allowed fitted change of eta over the window
    double max_dilatancy_rate = 0.02;       // allowed fitted |d eps_v / d eps_a|
};

struct SteadyStateCheck {
    bool reached = false;
    std::size_t first_index = 0;       // first sample of the window
    std::size_t samples = 0;           // samples in the window
    double stress_ratio_change = 0.0;  // fitted d eta / d eps_a times the window width
    double dilatancy_rate = 0.0;       // fitted d eps_v / d eps_a
    double stress_ratio = 0.0;         // mean eta over the window
};

// Reads axial_strain, volumetric_strain, q, p (p' > 0). A window with fewer than two distinct
// axial strains (or a test shorter than the window) is not at steady state.
SteadyStateCheck check_steady_state(const TriaxialSeries& series,
                                    const SteadyStateCriteria& criteria);

struct CriticalState {
    double stress_ratio = 0.0;     // M_cs
    double friction_angle = 0.0;   // phi_cs, radians
    double mean_stress = 0.0;      // mean p' over the window
    double deviator_stress = 0.0;  // mean q over the window
};

// M_cs and phi_cs when the end of the test is at steady state; nothing otherwise.
std::optional<CriticalState> critical_state_at_end(const TriaxialSeries& series,
                                                   const SteadyStateCriteria& criteria);

}  // namespace grainlab::analysis
