#include "grainlab/analysis/linear_fit.hpp"

#include <stdexcept>

namespace grainlab::analysis {

namespace {
void require_same_size(std::span<const double> x, std::span<const double> y) {
    if (x.size() != y.size())
        throw std::invalid_argument("least-squares fit: x and y differ in length");
}
}  // namespace

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
    require_same_size(x, y);
    if (x.size() < 2) throw std::invalid_argument("line fit needs at least two points");
    const double n = static_cast<double>(x.size());
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    // Centred sums: no cancellation when x sits far from the origin (strains near 0.2, ln p near
    // 13).
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double dx = x[i] - mx, dy = y[i] - my;
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    if (sxx == 0.0) throw std::invalid_argument("line fit needs points with distinct x");
    LineFit fit;
    fit.slope = sxy / sxx;
    fit.intercept = my - fit.slope * mx;
    fit.r_squared = syy == 0.0 ? 1.0 : (sxy * sxy) / (sxx * syy);
    return fit;
}

double fit_slope_through_origin(std::span<const double> x, std::span<const double> y) {
    require_same_size(x, y);
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    if (sxx == 0.0) throw std::invalid_argument("fit through the origin needs a point with x != 0");
    return sxy / sxx;
}

}  // namespace grainlab::analysis
