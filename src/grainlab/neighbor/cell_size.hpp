#pragma once
// The design radius of the neighbour grid. A grid whose cells fit the largest particle is
// right for a narrow grading; for a wide one (paper 002 sand: d_max / d_min = 20.6) such
// cells hold hundreds of small particles and every small particle would test them all. The
// cells are then sized for the bulk of the particles (the radius 90% of them do not exceed)
// and the few larger ones search as many cells as their reach needs.
#include <algorithm>
#include <vector>

namespace grainlab::neighbor {

inline double grid_radius(const std::vector<double>& radius) {
    if (radius.empty()) return 0.0;
    const auto [lo, hi] = std::minmax_element(radius.begin(), radius.end());
    constexpr double narrow_grading = 1.5;  // r_max / r_min up to which cells fit r_max
    if (*hi <= narrow_grading * *lo) return *hi;
    std::vector<double> sorted(radius);
    const auto bulk = sorted.begin() + static_cast<std::ptrdiff_t>(0.9 * (sorted.size() - 1));
    std::nth_element(sorted.begin(), bulk, sorted.end());
    return *bulk;
}

}  // namespace grainlab::neighbor
