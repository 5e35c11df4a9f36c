#pragma once
// Reads a grading table (grading = { ... } in [sample.gas]) into a prep::GradingSpec:
//   { diameter = "0.5 mm" }                                  monodisperse
//   { diameter_min = "0.2 mm", diameter_max = "0.6 mm" }     uniform by number
//   { d50 = "0.3 mm", cu = 3 }                               log-linear by mass
//   { sieves = ["0.1 mm", ...], passing = [0, ..., 100] }    a sieve analysis (% by mass)
// each with an optional max_size_ratio (docs/theory/sample-preparation.md).
#include "grainlab/io/toml_reader.hpp"
#include "grainlab/prep/grading.hpp"

namespace grainlab::io {

// Throws InputError naming the file and key path.
prep::GradingSpec read_grading(TableReader t);

}  // namespace grainlab::io
