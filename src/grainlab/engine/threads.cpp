#include "grainlab/engine/threads.hpp"

#include <charconv>
#include <cstdlib>
#include <string_view>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace grainlab::engine {

int choose_thread_count(std::optional<int> requested) {
    if (requested) return *requested;
    if (const char* env = std::getenv("OMP_NUM_THREADS")) {
        // OMP_NUM_THREADS may be a list ("4,2" for nested levels); the first entry counts.
        const std::string_view text(env);
        int value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec == std::errc() && value > 0) return value;
    }
    return 1;
}

int set_thread_count(int threads) {
#ifdef _OPENMP
    omp_set_num_threads(threads > 0 ? threads : 1);
    return omp_get_max_threads();
#else
    (void)threads;
    return 1;
#endif
}

void run_with_grainlab_wait_policy(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT") ||
        std::getenv("KMP_BLOCKTIME"))
        return;  // the user's choice, or this is the program executed again
    if (setenv("OMP_WAIT_POLICY", "passive", 0) != 0) return;
    execv("/proc/self/exe", argv);  // returns only when it failed: go on as we are
}

bool built_with_openmp() {
#ifdef _OPENMP
    return true;
#else
    return false;
#endif
}

int max_threads() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

int thread_number() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

int team_size() {
#ifdef _OPENMP
    return omp_get_num_threads();
#else
    return 1;
#endif
}

}  // namespace grainlab::engine
