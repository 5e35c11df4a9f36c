#pragma once
// Viscous damping ratios that give a prescribed coefficient of restitution.
#include <cmath>
#include <numbers>

namespace grainlab::contact {

// Damping ratio gamma = c / (2 sqrt(m* k)) of a linear spring-dashpot whose restitution is e:
// e = exp(-gamma pi / sqrt(1 - gamma^2))  =>  gamma = -ln e / sqrt(pi^2 + ln^2 e).
inline double linear_damping_ratio(double restitution) {
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

// Hertzian dashpot coefficient factor (Tsuji et al. 1992 form, as LIGGGHTS uses):
// c = 2 sqrt(5/6) beta sqrt(S m*), with S the tangent stiffness and
// beta = -ln e / sqrt(ln^2 e + pi^2).
inline double hertz_damping_factor(double restitution) {
    return 2.0 * std::sqrt(5.0 / 6.0) * linear_damping_ratio(restitution);
}

}  // namespace grainlab::contact
