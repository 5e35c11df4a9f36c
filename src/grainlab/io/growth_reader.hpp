#pragma once
// Reads a stage's [stages.grow] table: a fixed `factor`, or a target (`pressure`,
// `porosity` or `void_ratio`) with the servo's settings, the preparation friction and the
// equilibrium criteria (docs/theory/sample-preparation.md, "Radius growth"; the keys are in
// examples/README.md).
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

// Throws InputError naming the file and key path.
Growth read_growth(TableReader t);

}  // namespace grainlab::io
