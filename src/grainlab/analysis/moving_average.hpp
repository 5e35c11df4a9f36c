#pragma once
// Centred moving-average smoothing of a sampled signal (paper 003, sections 5.1 and 6.1:
// each value is the mean of the 50 (or 500) samples before it, itself and the 50 (or 500)
// after it; paper 002 smooths the incremental strains the same way before computing the
// plastic dilatancy, Fig 14).
//
//     y_i = 1 / (2 h_i + 1) * sum_{k = i - h_i}^{i + h_i} x_k,   h_i = min(h, i, n - 1 - i)
//
// Near the ends the window shrinks symmetrically (h_i < h), so the filter never shifts a
// value in time and leaves a straight line unchanged everywhere, the end points included.
#include <cstddef>
#include <span>
#include <vector>

namespace grainlab::analysis {

std::vector<double> moving_average(std::span<const double> values, std::size_t half_width);

}  // namespace grainlab::analysis
