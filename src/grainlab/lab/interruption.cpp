#include "grainlab/lab/interruption.hpp"

#include <csignal>

#include "grainlab/parallel/rank_team.hpp"

namespace grainlab::lab {
namespace {

volatile std::sig_atomic_t received_signal = 0;

extern "C" void note_signal(int signal_number) { received_signal = signal_number; }

}  // namespace

void watch_for_interruption() {
    received_signal = 0;
    std::signal(SIGINT, note_signal);
    std::signal(SIGTERM, note_signal);
}

// The ranks of a run (parallel/rank_team.hpp) may see a signal at different steps: they stop
// together, at the first step after which any of them has seen one.
void stop_if_interrupted(long long stage_steps) {
    const int signal_number = parallel::RankTeam::world().max_of(received_signal);
    if (signal_number != 0) throw Interrupted(signal_number, stage_steps);
}

}  // namespace grainlab::lab
