#include "grainlab/analysis/principal_values.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace grainlab::analysis {

std::array<double, 3> principal_values(const Tensor3& t) {
    const double a00 = t[0], a11 = t[4], a22 = t[8];
    const double a01 = 0.5 * (t[1] + t[3]), a02 = 0.5 * (t[2] + t[6]), a12 = 0.5 * (t[5] + t[7]);
    const double off = a01 * a01 + a02 * a02 + a12 * a12;
    std::array<double, 3> values{a00, a11, a22};
    if (off > 0.0) {
        // A = m I + s B with B traceless, |B|^2 = 6; the roots of det(B - x I) = 0 are
        // 2 cos(theta + 2 pi k / 3) with cos(3 theta) = det(B) / 2.
        const double m = (a00 + a11 + a22) / 3.0;
        const double d0 = a00 - m, d1 = a11 - m, d2 = a22 - m;
        const double s = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0);
        const double b00 = d0 / s, b11 = d1 / s, b22 = d2 / s;
        const double b01 = a01 / s, b02 = a02 / s, b12 = a12 / s;
        const double det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) +
                           b02 * (b01 * b12 - b11 * b02);
        const double theta = std::acos(std::clamp(0.5 * det, -1.0, 1.0)) / 3.0;
        values[0] = m + 2.0 * s * std::cos(theta);
        values[2] = m + 2.0 * s * std::cos(theta + 2.0 * std::numbers::pi / 3.0);
        values[1] = 3.0 * m - values[0] - values[2];
    }
    std::sort(values.begin(), values.end(), std::greater<>());
    return values;
}

}  // namespace grainlab::analysis
