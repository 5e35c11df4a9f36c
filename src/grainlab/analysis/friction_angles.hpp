#pragma once
// Conversions between stress or strain ratios and the friction and dilatancy angles of
// soil mechanics. Angles in radians; compression positive throughout.
#include <cmath>
#include <numbers>

namespace grainlab::analysis {

// Paper 001, eq 2 (paper 003, eq 6.5): (sigma1/sigma3) = (1 + sin phi) / (1 - sin phi), so
// sin phi = (R - 1) / (R + 1) with R = sigma1 / sigma3.
inline double friction_angle_from_principal_ratio(double principal_ratio) {
    return std::asin((principal_ratio - 1.0) / (principal_ratio + 1.0));
}

// Triaxial compression, Mohr-Coulomb: M = q / p' = 6 sin phi / (3 - sin phi), hence
// sin phi = 3 M / (6 + M).
inline double friction_angle_from_stress_ratio(double stress_ratio) {
    return std::asin(3.0 * stress_ratio / (6.0 + stress_ratio));
}

// Triaxial extension (the axial stress the minor one), Mohr-Coulomb: M_e = |q| / p' =
// 6 sin phi / (3 + sin phi), hence sin phi = 3 M_e / (6 - M_e).
inline double friction_angle_from_extension_stress_ratio(double stress_ratio) {
    return std::asin(3.0 * stress_ratio / (6.0 - stress_ratio));
}

// In the plane (paper 003, eq 6.5 with p' = (s1 + s3) / 2, q = s1 - s3): sin phi = eta / 2,
// in compression and in extension alike.
inline double friction_angle_from_planar_stress_ratio(double stress_ratio) {
    return std::asin(0.5 * stress_ratio);
}

inline double stress_ratio_from_friction_angle(double friction_angle) {
    const double s = std::sin(friction_angle);
    return 6.0 * s / (3.0 - s);
}

// Paper 001, eq 3: d eps_v / d eps_1 = -2 sin psi / (1 - sin psi). Solved for psi with
// r = d eps_v / d eps_a: sin psi = -r / (2 - r). Dilation (eps_v falling while eps_a rises,
// r < 0) gives psi > 0.
inline double dilatancy_angle_from_rate(double volumetric_per_axial_rate) {
    const double r = volumetric_per_axial_rate;
    return std::asin(-r / (2.0 - r));
}

// Jaky: K0 = 1 - sin phi (paper 003, eq 2.4), hence phi = asin(1 - K0).
inline double jaky_friction_angle(double k0) { return std::asin(1.0 - k0); }

inline double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

}  // namespace grainlab::analysis
