#include "grainlab/analysis/moving_average.hpp"

#include <algorithm>

namespace grainlab::analysis {

std::vector<double> moving_average(std::span<const double> values, std::size_t half_width) {
    const std::size_t n = values.size();
    std::vector<double> smoothed(n);
    // Prefix sums make every window O(1); the values are O(1) strains or stresses, so the
    // sums lose nothing that matters against the noise being filtered.
    std::vector<double> prefix(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + values[i];
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t h = std::min({half_width, i, n - 1 - i});
        const double sum = prefix[i + h + 1] - prefix[i - h];
        smoothed[i] = sum / static_cast<double>(2 * h + 1);
    }
    return smoothed;
}

}  // namespace grainlab::analysis
