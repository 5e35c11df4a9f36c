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

// A count or index of grid cells from a real value, clamped to [lo, hi] before the
// conversion: a coordinate far outside the grid (1e40 m, read from a file) or not a number
// must not reach the conversion to int, whose result would be undefined.
inline int clamped_cells(double value, int lo, int hi) {
    if (!(value > lo)) return lo;  // NaN too
    if (!(value < hi)) return hi;
    return static_cast<int>(value);
}

}  // namespace grainlab::neighbor
