#pragma once
// Critical-state line fitted to the end points (p', q, e) of tests sheared to critical state
// (paper 002, Fig 2 and Table 1):
//
//     q = M p'                                 least squares through the origin
//     e_cs(p') = Gamma - lambda ln(p' / p_ref)  least-squares line in e : ln p'
//
// and the state parameter of a sample (Been & Jefferies 1985), psi_0 = e_0 - e_cs(p'_0):
// negative for samples denser than critical (they dilate), positive for looser ones.
// Gamma depends on the reference pressure p_ref, which is kept with the line (1 kPa unless
// chosen otherwise).
#include <span>

namespace grainlab::analysis {

struct CriticalStateLine {
    double critical_ratio = 0.0;         // M
    double gamma = 0.0;                  // Gamma, void ratio at p' = p_ref
    double lambda = 0.0;                 // slope in e : ln p'
    double reference_pressure = 1000.0;  // p_ref, Pa
    double r_squared_void_ratio = 0.0;   // of the e : ln p' fit

    double void_ratio(double mean_stress) const;                          // e_cs(p')
    double state_parameter(double void_ratio, double mean_stress) const;  // psi
};

// Needs at least two end points at distinct p' (all positive).
CriticalStateLine fit_critical_state_line(std::span<const double> mean_stress,
                                          std::span<const double> deviator_stress,
                                          std::span<const double> void_ratio,
                                          double reference_pressure = 1000.0);

}  // namespace grainlab::analysis
