#pragma once
// Isotropic consolidation and density control (docs/theory/sample-preparation.md).
// The sample is loaded to p0 by its servo walls (their targets become p0) or by the
// periodic cell (every axis stress-controlled at p0), with the particles' friction set to
// the preparation value mu_prep, until static equilibrium (lab/equilibrium.hpp); then the
// test friction is restored and the sample brought to equilibrium again (paper 002).
// With a target void ratio, mu_prep is searched for: lower mu_prep gives a denser sample.
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/stage_runner.hpp"

namespace grainlab::lab {

struct ConsolidationRun {
    std::vector<SeriesRow> rows;  // the time series of the run kept (the accepted trial)
    nlohmann::ordered_json report;
};

// Consolidates `sim` as `stage.consolidate` says, each equilibrium taking at most
// `max_steps`. Throws NumericalError when equilibrium is not reached in time, and
// InputError when the target void ratio lies outside what mu_prep can reach (the message
// gives the reachable range found).
ConsolidationRun consolidate(engine::Simulation& sim, const io::Stage& stage, long long max_steps,
                             std::ostream& progress);

}  // namespace grainlab::lab
