#pragma once
// Logarithm and cube root built from exact IEEE operations (+, -, *, /, frexp, ldexp) only,
// so that quantities drawn from a RandomStream through them are the same to the bit on every
// platform: std::log and std::cbrt are not required to be correctly rounded, and maths
// libraries differ in their last bit. Both are accurate to a few units in the last place.
#include <cmath>

namespace grainlab::prep {

// Natural logarithm of x > 0. With x = m 2^e and m in [1/sqrt 2, sqrt 2),
// ln x = e ln 2 + 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.172; the atanh series
// 2 (s + s^3/3 + s^5/5 + ...) is cut where s^26 < 1e-19.
inline double portable_log(double x) {
    int exponent = 0;
    double m = std::frexp(x, &exponent);  // m in [0.5, 1)
    if (m < 0x1.6a09e667f3bcdp-1) {       // 1/sqrt(2)
        m *= 2.0;
        --exponent;
    }
    const double s = (m - 1.0) / (m + 1.0), s2 = s * s;
    double series = 0.0;
    for (int k = 12; k >= 0; --k) series = series * s2 + 1.0 / (2 * k + 1);
    constexpr double ln2 = 0x1.62e42fefa39efp-1;
    return exponent * ln2 + 2.0 * s * series;
}

// Cube root of x > 0. With x = z 2^(3q) and z in [0.5, 4), cbrt x = cbrt(z) 2^q; cbrt(z) by
// Newton's iteration y <- (2y + z/y^2)/3 from a linear guess within 8% (error squares each step).
inline double portable_cbrt(double x) {
    int exponent = 0;
    double z = std::frexp(x, &exponent);  // z in [0.5, 1)
    int remainder = exponent % 3;
    if (remainder < 0) remainder += 3;
    z = std::ldexp(z, remainder);
    double y = 0.7 + 0.23 * z;
    for (int k = 0; k < 7; ++k) y = (2.0 * y + z / (y * y)) / 3.0;
    return std::ldexp(y, (exponent - remainder) / 3);
}

}  // namespace grainlab::prep
