#include "grainlab/prep/random_close_packing.hpp"

#include <cmath>

namespace grainlab::prep {

double random_close_packing_fraction(std::span<const double> radii) {
    constexpr double equal_spheres = 0.634, c1 = 0.0658, c2 = 0.0857;
    if (radii.empty()) return equal_spheres;
    const double n = static_cast<double>(radii.size());
    double mean = 0.0;
    for (double r : radii) mean += r;
    mean /= n;
    double m2 = 0.0, m3 = 0.0;
    for (double r : radii) {
        const double d = r - mean;
        m2 += d * d;
        m3 += d * d * d;
    }
    m2 /= n;
    m3 /= n;
    if (!(m2 > 0.0)) return equal_spheres;
    const double sigma = std::sqrt(m2);
    const double delta = sigma / mean, skewness = m3 / (m2 * sigma);
    return equal_spheres + c1 * delta + c2 * skewness * delta * delta;
}

}  // namespace grainlab::prep
