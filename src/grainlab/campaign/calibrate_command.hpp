#pragma once
// grainlab calibrate CALIBRATION.toml -o DIR [--jobs N] [--resume] | --plan
// Fits the free parameters of a base scenario to its targets (campaign/calibration_file.hpp):
// first a latin-hypercube design of `initial_design` points run in parallel (at most N at a
// time), then NLopt's derivative-free local search (BOBYQA, COBYLA or Nelder-Mead; Powell
// 2009, Powell 1994, Nelder & Mead 1965) from the best of them, in the unit cube of the
// parameters (log-scaled where asked), one run per evaluation, until the objective changes
// by less than `tolerance`, the evaluation budget or the time budget is spent. Each run is an
// ordinary `grainlab run` in DIR/evaluations/<n>/. Writes DIR/history.csv (every evaluation:
// phase, parameters, status, objective, each target), DIR/best.toml (the base scenario with
// the best parameters, runnable as is when the base names no file by a relative path) and
// DIR/calibration.json. --resume reuses every evaluation whose folder completed with the same
// overrides (the search is deterministic, so it retraces its steps to where it stopped).
// --plan checks the base scenario at every initial point as `grainlab check` would (exit 4
// when some point is invalid). Exit 0 when a best point was found, 4 when no evaluation completed, 2 for bad input,
// 130/143 when interrupted.
#include <filesystem>
#include <optional>
#include <ostream>

namespace grainlab::campaign {

struct CalibrateOptions {
    std::filesystem::path file, outdir;
    std::optional<int> jobs;
    bool resume = false;
    bool plan = false;  // check the base scenario at each initial point, without running
};

int calibrate_command(const CalibrateOptions& options, std::ostream& log);

}  // namespace grainlab::campaign
