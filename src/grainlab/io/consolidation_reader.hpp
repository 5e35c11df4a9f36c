#pragma once
// Reads a stage's [stages.consolidate] table: p0, mu_prep or the target void ratio and its
// search, and the equilibrium criteria (docs/theory/sample-preparation.md; the keys are in
// examples/README.md).
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

// `stage` is the stage being read (its wall servos so far): the consolidation needs a sample
// it can load, a fully periodic box or servo walls. Throws InputError naming the key path.
Consolidation read_consolidation(TableReader t, const Scenario& scenario, const Stage& stage);

}  // namespace grainlab::io
