#pragma once
// Progress of a stage on stderr: on a terminal, one line redrawn in place (a bar, the step,
// the simulated time, the balance error and the ETA, at most four times a second); in a
// file or a pipe, a plain line every tenth of the steps. Wall-clock figures go here only,
// never into the output files.
#include <chrono>
#include <ostream>
#include <string>

#include "grainlab/engine/simulation.hpp"

namespace grainlab::lab {

class ProgressLine {
  public:
    ProgressLine(std::ostream& out, std::string label, long long max_steps);

    // After step k of max_steps; `done` when the stage ends there (early or not).
    void update(long long k, const engine::Simulation& sim, bool done);

  private:
    using clock = std::chrono::steady_clock;

    std::ostream& out_;
    std::string label_;
    long long max_steps_;
    long long stride_;
    bool terminal_;
    clock::time_point started_, last_drawn_;
};

}  // namespace grainlab::lab
