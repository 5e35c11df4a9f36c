#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a run: the handler only raises a flag; the step loop
// (lab/stage_runner.cpp, advance) finishes the step it is in, then throws Interrupted, and
// the run command writes a consistent summary ("status": "interrupted") naming the stage
// to resume. `grainlab run --resume OUTDIR` continues from the checkpoint at that stage's
// start (docs/protocols.md).
#include <stdexcept>
#include <string>

namespace grainlab::lab {

class Interrupted : public std::runtime_error {
  public:
    explicit Interrupted(int signal_number)
        : std::runtime_error("interrupted by signal " + std::to_string(signal_number)),
          signal_(signal_number) {}
    int signal_number() const { return signal_; }
    int exit_status() const { return 128 + signal_; }  // the shell's convention

  private:
    int signal_;
};

// Installs the SIGINT and SIGTERM handlers (for the length of a run).
void watch_for_interruption();
// Throws Interrupted once a signal has arrived.
void stop_if_interrupted();

}  // namespace grainlab::lab
