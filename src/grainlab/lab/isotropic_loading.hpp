#pragma once
// Isotropic loading to a mean stress and waiting for static equilibrium there: the building
// block of consolidation (lab/consolidation.hpp) and of the isotropic loading, unloading and
// probe protocols. The sample is loaded by its servo walls (their targets become p) or, in
// a periodic cell without walls, by servo control of the cell on all three axes.
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/equilibrium.hpp"
#include "grainlab/lab/stage_runner.hpp"

namespace grainlab::lab {

bool fully_periodic_without_walls(const engine::Simulation& sim);

// Sets every active servo's target to `pressure`, or the cell's three axes to stress control
// at `pressure` (with the relaxation and rate cap of `cell_rates` when given). Speed caps
// given as "auto" are set for `inertia_number` (lab/automatic_speeds.hpp); returns those it
// set, {wall name or "cell": m/s or 1/s}.
nlohmann::ordered_json load_isotropically(engine::Simulation& sim,
                                          const std::optional<boundary::CellLoading>& cell_rates,
                                          double pressure, double inertia_number);

// What the sample's boundaries can hold isotropic (lab/equilibrium.hpp): the full tensor in
// a periodic cell, the mean radial and axial stresses in a cylinder, else the normal stresses.
IsotropyMeasure isotropy_measure(const engine::Simulation& sim);

struct EquilibriumRun {
    long long steps = 0;
    EquilibriumState state;
};

// Advances (observing every stage.output_interval steps, each observed row appended to
// `rows`) until the sample is in equilibrium at `pressure`; throws NumericalError naming
// the stage and `label` with every criterion's value when `max_steps` do not suffice.
EquilibriumRun equilibrate(engine::Simulation& sim, const io::Stage& stage,
                           const io::EquilibriumCriteria& criteria, double pressure,
                           long long max_steps, const std::string& label,
                           std::vector<SeriesRow>& rows, std::ostream& progress);

nlohmann::ordered_json describe(const EquilibriumState& state);

}  // namespace grainlab::lab
