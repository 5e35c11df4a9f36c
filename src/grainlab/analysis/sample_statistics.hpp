#pragma once
// Mean, standard deviation and coefficient of variation of a set of values. The standard
// deviation is the population one (divides by n): the sets analysed here (the 36 rose bins
// of paper 002, Fig 9; the layers of a sample) are complete, not samples of a larger set.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>

namespace grainlab::analysis {

inline double mean(std::span<const double> values) {
    if (values.empty()) throw std::invalid_argument("mean of an empty set");
    double sum = 0.0;
    for (double v : values) sum += v;
    return sum / static_cast<double>(values.size());
}

inline double standard_deviation(std::span<const double> values) {
    const double m = mean(values);
    double sum = 0.0;
    for (double v : values) sum += (v - m) * (v - m);
    return std::sqrt(sum / static_cast<double>(values.size()));
}

// c_v = standard deviation / mean (paper 002, notation "Cv"); 0 for a set of zeros, whose
// bins are as alike as bins can be.
inline double coefficient_of_variation(std::span<const double> values) {
    const double m = mean(values);
    const double s = standard_deviation(values);
    if (m == 0.0) return s == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    return s / std::abs(m);
}

// Largest |v - mean| / |mean|: the worst single deviation from the average, in relative terms.
inline double max_relative_deviation(std::span<const double> values) {
    const double m = mean(values);
    double worst = 0.0;
    for (double v : values) worst = std::max(worst, std::abs(v - m));
    if (m == 0.0) return worst == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    return worst / std::abs(m);
}

}  // namespace grainlab::analysis
