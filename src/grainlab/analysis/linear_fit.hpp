#pragma once
// Ordinary least-squares fits used by the parameter extractions: a straight line
// y = intercept + slope x, and a line through the origin y = slope x.
#include <cstddef>
#include <span>

namespace grainlab::analysis {

struct LineFit {
    double slope = 0.0;
    double intercept = 0.0;
    double r_squared = 0.0;  // 1 for collinear points; 1 also when y is constant
};

// Needs at least two points with distinct x; throws std::invalid_argument otherwise.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

// slope = sum x y / sum x^2; needs at least one x != 0.
double fit_slope_through_origin(std::span<const double> x, std::span<const double> y);

}  // namespace grainlab::analysis
