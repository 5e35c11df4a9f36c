#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a run: the handler only raises a flag; the step loop
// (lab/stage_runner.cpp, advance) finishes the step it is in, then throws Interrupted, and
// the run command writes a consistent summary ("status": "interrupted") naming the stage
// to resume. `grainlab run --resume OUTDIR` continues an axial test from the step it stopped
// at (lab/stage_progress.hpp), any other stage from the checkpoint at its start
// (docs/protocols.md).
#include <stdexcept>
#include <string>

namespace grainlab::lab {

class Interrupted : public std::runtime_error {
  public:
    Interrupted(int signal_number, long long stage_steps)
        : std::runtime_error("interrupted by signal " + std::to_string(signal_number)),
          signal_(signal_number),
          stage_steps_(stage_steps) {}
    int signal_number() const { return signal_; }
    int exit_status() const { return 128 + signal_; }  // the shell's convention
    // Steps of the loop it stopped (those of its stage for an axial test), all complete.
    long long stage_steps() const { return stage_steps_; }

  private:
    int signal_;
    long long stage_steps_;
};

// Installs the SIGINT and SIGTERM handlers (for the length of a run).
void watch_for_interruption();
// Throws Interrupted once a signal has arrived, after `stage_steps` steps of the loop.
void stop_if_interrupted(long long stage_steps);

}  // namespace grainlab::lab
