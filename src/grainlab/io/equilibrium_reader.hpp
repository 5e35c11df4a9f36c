#pragma once
// The equilibrium criteria keys a stage that waits for static equilibrium accepts
// (stress_tolerance, isotropy_tolerance, unbalanced_force_ratio, kinetic_ratio; the
// criteria are in lab/equilibrium.hpp).
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

// Replaces the criteria `t` gives (each > 0); the others keep their values.
void read_equilibrium_criteria(TableReader& t, EquilibriumCriteria& criteria);

}  // namespace grainlab::io
