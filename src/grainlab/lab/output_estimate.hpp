#pragma once
// How much a run will write, estimated before it starts, so that a folder on a disk too
// full for it is said at once rather than found after hours (the write that fails then
// still stops the run with exit 74, io/atomic_file.hpp). The estimate is an upper bound of
// the usual: every stage taken to its step limit, a consolidation's equilibrium once.
#include <cstdint>
#include <filesystem>
#include <ostream>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"

namespace grainlab::lab {

// Bytes of the time series, samples, states, checkpoints and VTK snapshots of `scenario`
// run on `sim` (as it is before the first stage).
std::uintmax_t estimate_output_bytes(const io::Scenario& scenario, const engine::Simulation& sim);

// Prints a warning on `log` when the file system of `outdir` has less free space than
// `needed`; says nothing when the free space cannot be known.
void warn_if_short_of_space(const std::filesystem::path& outdir, std::uintmax_t needed,
                            std::ostream& log);

}  // namespace grainlab::lab
