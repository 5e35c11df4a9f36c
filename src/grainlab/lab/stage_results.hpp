#pragma once
// The macro parameters and energy figures of one stage, extracted from the rows of its time
// series by the analysis functions (docs/theory/macro-parameters.md, "In summary.json").
// Strains are counted from the stage's first row; z is the axial direction, compressed:
// sigma1 = szz, sigma3 = (sxx + syy) / 2, q = sigma1 - sigma3 (extension: below). A parameter that
// does not apply to the stage, or that its rows cannot give, is left out.
//
//   every stage with a volume       void_ratio_initial, void_ratio_final
//   drained_triaxial,               E50_Pa, nu50, q_peak_Pa, axial_strain_at_peak,
//   undrained_triaxial, and a       phi_peak_deg, E_initial_Pa, psi_dilatancy_deg and
//   generic stage that shears       dilation_rate_at_peak, _max, _end (not undrained),
//                                   phi_cs_deg and M_cs (only at steady state at the end,
//                                   by the reading's criteria)
//   oedometer                       K0, phi_K0_deg
//   shear_probe                     G_Pa
//   isotropic_probe                 kappa
//   every stage                     energy: the final ledger, the stage's W_boundary and
//                                   energy_error, energy_error_rel (their ratio)
#include <nlohmann/json.hpp>
#include <span>

#include "grainlab/analysis/steady_state.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/series_row.hpp"

namespace grainlab::lab {

// A generic stage shears when, at some row, its triaxial shear strain eps_q (paper 002,
// eq 8) has grown from its start by at least `generic_shear_strain` and by at least
// `generic_shear_to_volume_ratio` times |eps_v| (so an isotropic compression does not count).
inline constexpr double generic_shear_strain = 1e-3;
inline constexpr double generic_shear_to_volume_ratio = 0.25;

// The sense of an axial test's drive (`extension = true` in [stages.loading]).
enum class AxialSense { compression, extension };

// How a stage's rows are read: the sense of an axial test and the steady-state check behind
// phi_cs (the stage's [stages.stop] steady_* keys, else the defaults).
struct ResultsReading {
    AxialSense sense = AxialSense::compression;
    analysis::SteadyStateCriteria steady_state;
};

// In extension the shear is read as it is driven: sigma1 the lateral stress, sigma3 the axial
// one; q_peak_Pa and axial_strain_at_peak keep their (negative) signs, phi_peak_deg is from
// max sigma1 / sigma3, M_cs = |q| / p' with sin phi_cs = 3 M / (6 - M); E50, nu50 and psi
// are of compression and left out.
nlohmann::ordered_json stage_results(io::Protocol protocol, std::span<const io::SeriesRow> rows,
                                     const ResultsReading& reading = {});

// Adds the keys of `extra` that `results` does not hold yet (what a stage put there first,
// such as a consolidation's report, stays).
void merge_results(nlohmann::ordered_json& results, const nlohmann::ordered_json& extra);

}  // namespace grainlab::lab
