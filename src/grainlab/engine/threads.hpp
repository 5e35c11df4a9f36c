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

// How the engine's threads wait between loops. GNU OpenMP spins some 300,000 turns before it
// sleeps; on a machine whose cores are busy with other work a spinning thread takes the core
// the thread it waits for needs, and a run with two threads can take many times as long
// (docs/performance.md, "Threads on a busy machine": 3.5 times longer than with one thread
// under a competing load). grainlab therefore runs with OMP_WAIT_POLICY = passive, waiting
// threads sleep at once (4 % slower on an idle machine, no collapse on a busy one), unless
// the user chose a policy (OMP_WAIT_POLICY, GOMP_SPINCOUNT or KMP_BLOCKTIME). The runtime
// reads its environment when it is loaded, before main, so the program sets the variables
// and executes itself again (/proc/self/exe) once, first thing in main; where that fails it
// goes on with the runtime's default.
void run_with_grainlab_wait_policy(char** argv);

// The threads a parallel region would start now (1 without OpenMP).
int max_threads();
// Inside a parallel region: this thread's number and the team's size (0 and 1 outside).
int thread_number();
int team_size();

}  // namespace grainlab::engine
