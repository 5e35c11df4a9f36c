#pragma once
// The number of threads the engine's loops use. Results do not depend on it (see
// docs/ARCHITECTURE.md, Determinism); without OpenMP the engine always runs on one thread.
#include <optional>

namespace grainlab::engine {

// Threads for a run: `requested` when given, else OMP_NUM_THREADS when set, else 1.
int choose_thread_count(std::optional<int> requested);

// Sets the threads of the following steps; returns the number in effect.
int set_thread_count(int threads);

bool built_with_openmp();

// The threads a parallel region would start now (1 without OpenMP).
int max_threads();
// Inside a parallel region: this thread's number and the team's size (0 and 1 outside).
int thread_number();
int team_size();

}  // namespace grainlab::engine
