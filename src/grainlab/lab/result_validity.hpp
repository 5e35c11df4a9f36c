#pragma once
// Whether a stage's results are what their names say (docs/theory/macro-parameters.md,
// "When a result is valid"), and whether the stage reached what it was run for. A result
// that fails its condition stays in summary.json, marked, and is warned about on the console
// and in the report:
//   q_peak_Pa, axial_strain_at_peak,   a peak: the stress ratio eta = q / p' fell after its
//   phi_peak_deg, psi_dilatancy_deg,   largest value by at least `peak_confirmation_drop` of
//   E50_Pa, nu50                       it, or the stage ended by its own stop criterion (the
//                                      largest by the stop strain is then what the test
//                                      defines); a secant at half of a q still rising is not
//                                      E50, nor the steepest dilation so far psi
//   nu50                               also within [0, 0.5] (an isotropic elastic solid's
//                                      range; outside it the radial strain is not elastic)
//   phi_cs_deg, M_cs                   reported only at steady state (lab/stage_results.hpp)
// A stage has converged unless it was cut short: a protocol stage stopped by its step limit
// while it has a stop criterion, or a growth whose radii did not reach their targets.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "grainlab/io/scenario.hpp"
#include "grainlab/io/series_row.hpp"

namespace grainlab::lab {

inline constexpr double peak_confirmation_drop = 0.02;

struct ResultValidity {
    // Each result with a condition: "valid" or "not valid: <why>".
    nlohmann::ordered_json validity = nlohmann::ordered_json::object();
    bool converged = true;
    std::string convergence;  // why not, when not

    // The warnings a user must see, one line each (empty when all is well).
    std::vector<std::string> warnings(const std::string& stage) const;
};

// Reads the stage's results (as stage_results and the stage's own run wrote them) and its
// rows.
ResultValidity result_validity(const io::Stage& stage, const nlohmann::ordered_json& results,
                               std::span<const io::SeriesRow> rows);

// Adds "validity" (when a result has a condition), "converged" and, when not, "convergence"
// to `results`.
void add_validity(nlohmann::ordered_json& results, const ResultValidity& validity);

}  // namespace grainlab::lab
