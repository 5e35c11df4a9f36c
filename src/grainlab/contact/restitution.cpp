#include "grainlab/contact/restitution.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include <fmt/format.h>

#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/errors.hpp"

namespace grainlab::contact {
namespace {

constexpr double max_linear_damping_ratio = 0.999;  // underdamped
constexpr double max_hertz_damping_factor = 6.0;

// Solves f(x) = target on [0, hi] for a decreasing f by bisection.
double invert_decreasing(const std::function<double(double)>& f, double target, double hi) {
    double lo = 0.0;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

double linear_restitution(double g) {
    if (g <= 0.0) return 1.0;
    // x(t) = e^{-g w t} sin(wd t) / wd; the force k x + c x' vanishes at wd t = pi - phi with
    // tan(phi) = 2 g sqrt(1 - g^2) / (1 - 2 g^2); the rebound speed is |x'| there.
    const double s = std::sqrt(1.0 - g * g);
    const double theta = std::numbers::pi - std::atan2(2.0 * g * s, 1.0 - 2.0 * g * g);
    return std::exp(-g * theta / s) * std::abs(std::cos(theta) - g / s * std::sin(theta));
}

double hertz_restitution(double d) {
    if (d <= 0.0) return 1.0;
    // RK4 on the dimensionless impact; the step is small against the contact time (~3.2).
    const double c = std::sqrt(1.5) * d;
    auto accel = [c](double x, double v) {
        if (x <= 0.0) return 0.0;
        const double force = x * std::sqrt(x) + c * std::sqrt(std::sqrt(x)) * v;
        return force > 0.0 ? -force : 0.0;
    };
    double x = 0.0, v = 1.0;
    const double h = 2e-4;
    for (int k = 0; k < 200000; ++k) {
        const double k1x = v, k1v = accel(x, v);
        const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
        x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        // Separated: the overlap closed, or the force vanished while moving apart.
        if (x <= 0.0 || (v < 0.0 && accel(x, v) == 0.0)) return -v;
    }
    return 0.0;
}

double minimum_restitution(LawKind law) {
    return law == LawKind::linear ? linear_restitution(max_linear_damping_ratio)
                                  : hertz_restitution(max_hertz_damping_factor);
}

namespace {
double damping_for(LawKind law, double restitution, const std::function<double(double)>& f,
                   double hi) {
    if (restitution >= 1.0) return 0.0;
    const double floor = minimum_restitution(law);
    if (!(restitution > floor))
        throw InputError(fmt::format(
            "restitution {} is below {:.3f}, the smallest the {} dashpot reaches without "
            "overdamping; expected a value in ({:.3f}, 1]",
            restitution, floor, law == LawKind::linear ? "linear" : "Hertz-Mindlin", floor));
    return invert_decreasing(f, restitution, hi);
}
}  // namespace

double linear_damping_ratio(double restitution) {
    return damping_for(LawKind::linear, restitution, linear_restitution, max_linear_damping_ratio);
}

double hertz_damping_factor(double restitution) {
    return damping_for(LawKind::hertz_mindlin, restitution, hertz_restitution,
                       max_hertz_damping_factor);
}

}  // namespace grainlab::contact
