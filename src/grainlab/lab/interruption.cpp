#include "grainlab/lab/interruption.hpp"

#include <csignal>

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

void stop_if_interrupted(long long stage_steps) {
    if (received_signal != 0) throw Interrupted(received_signal, stage_steps);
}

}  // namespace grainlab::lab
