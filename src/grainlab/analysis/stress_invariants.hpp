#pragma once
// Stress invariants of a 3x3 stress tensor stored row-major (index 3a + b), compression
// positive: mean stress p' and deviator stress q by paper 002, eqs 10-11, using the full
// tensor, and the stress ratio eta = q / p'. The tensor from the Love-Weber sum is
// symmetric only in equilibrium, so the shear terms use its symmetric part.
#include <array>
#include <cmath>

namespace grainlab::analysis {

using StressTensor = std::array<double, 9>;

// Symmetric part of the shear component (a, b), a != b.
inline double shear(const StressTensor& s, int a, int b) {
    return 0.5 * (s[3 * a + b] + s[3 * b + a]);
}

// Eq 11: p' = (sx + sy + sz) / 3.
inline double mean_stress(const StressTensor& s) { return (s[0] + s[4] + s[8]) / 3.0; }

// Eq 10: q = sqrt(((sx - sy)^2 + (sx - sz)^2 + (sy - sz)^2) / 2 + 3 (txy^2 + txz^2 + tyz^2)).
inline double deviator_stress(const StressTensor& s) {
    const double dxy = s[0] - s[4], dxz = s[0] - s[8], dyz = s[4] - s[8];
    const double txy = shear(s, 0, 1), txz = shear(s, 0, 2), tyz = shear(s, 1, 2);
    return std::sqrt(0.5 * (dxy * dxy + dxz * dxz + dyz * dyz) +
                     3.0 * (txy * txy + txz * txz + tyz * tyz));
}

// eta = q / p'; 0 when p' is not positive (a loose gas carries no mean stress).
inline double stress_ratio(const StressTensor& s) {
    const double p = mean_stress(s);
    return p > 0.0 ? deviator_stress(s) / p : 0.0;
}

// In 2D (docs/theory/two-dimensions.md) the invariants of the in-plane tensor: p' = (sx + sy)/2
// and q = s1 - s2 = sqrt((sx - sy)^2 + 4 txy^2), the stresses of Mohr's circle (paper 003), so
// that sin(phi) = (s1 - s2) / (s1 + s2) = eta / 2. `planar` picks them over eqs 10-11.
inline double mean_stress(const StressTensor& s, bool planar) {
    return planar ? 0.5 * (s[0] + s[4]) : mean_stress(s);
}
inline double deviator_stress(const StressTensor& s, bool planar) {
    if (!planar) return deviator_stress(s);
    const double d = s[0] - s[4], t = shear(s, 0, 1);
    return std::sqrt(d * d + 4.0 * t * t);
}
inline double stress_ratio(const StressTensor& s, bool planar) {
    const double p = mean_stress(s, planar);
    return p > 0.0 ? deviator_stress(s, planar) / p : 0.0;
}

}  // namespace grainlab::analysis
