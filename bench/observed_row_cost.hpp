#pragma once
// The cost of observing: what one row of a stage's time series adds to a step (the observed
// step's gathering, io::SeriesRow::of with its contact snapshot and fabric) and what a VTK
// snapshot of the particles and the contact network adds on top. Prints one OBSERVED_ROW
// line; a benchmark, nothing here judges the timings.
#include "dense_packing.hpp"

namespace grainlab::bench {

// `untimed` steps first, then `rows` steps of each kind, each kind timed on its own.
void run_observed_rows(const DensePacking& packing, long untimed, long rows, int threads);

}  // namespace grainlab::bench
