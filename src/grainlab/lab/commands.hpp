#pragma once
// The `run` and `check` commands behind the command line: they turn every failure into one
// message on `log` and an exit status (0 ok, 2 invalid input, 3 numerical failure, 128 + the
// signal when interrupted, 1 an unexpected error such as a full disk).
#include <filesystem>
#include <ostream>
#include <vector>

#include "grainlab/io/scenario_override.hpp"

namespace grainlab::lab {

// Runs every stage of the scenario. OUTDIR gets <stage>.csv and sample-<stage>.csv per
// stage and summary.json last; each file is written as NAME.partial and renamed when
// complete, and a failed run leaves a summary.json with "status": "failed". `overrides`
// (--set KEY=VALUE) change values of the scenario file; the summary lists them.
int run_command(const std::filesystem::path& scenario, const std::filesystem::path& outdir,
                std::ostream& log, const std::vector<io::ScenarioOverride>& overrides = {});

// Continues the run in OUTDIR that a signal interrupted ("status": "interrupted" in its
// summary.json) or that was killed ("running", and no process holds the folder): the
// completed stages are kept; an axial test in the periodic cell goes on from its newest
// checkpoint (lab/stage_checkpoints.hpp), any other stage
// is run again from the checkpoint at its start (the previous stage's sample-<stage>.state,
// or checkpoint-start.state); then the rest, with the interrupted run's overrides. The
// results are those of an uninterrupted run, bit for bit.
int resume_command(const std::filesystem::path& outdir, std::ostream& log);

// Validates the scenario as `run` would (including building the sample and choosing the
// time step) without running it; prints a short description on `out`.
int check_command(const std::filesystem::path& scenario, std::ostream& out, std::ostream& log,
                  const std::vector<io::ScenarioOverride>& overrides = {});

}  // namespace grainlab::lab
