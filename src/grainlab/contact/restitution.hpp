#pragma once
// Contact dashpots set from a coefficient of restitution e. The dashpot acts with the
// "no tension" rule (the total normal force never pulls), so a contact ends when the spring
// and dashpot forces cancel, before the overlap returns to zero. The textbook relation
// e = exp(-gamma pi / sqrt(1 - gamma^2)) ignores this and overestimates the rebound; here the
// damping is calibrated on the no-tension model itself:
//   linear:  closed form of the clipped damped oscillator;
//   Hertz:   the dimensionless impact x'' = -x^(3/2) - sqrt(3/2) D x^(1/4) x', x(0) = 0,
//            x'(0) = 1 (dashpot c = D sqrt(m* dFn/dalpha), Tsuji et al. 1992), whose
//            restitution depends on D alone, integrated once per material pair.
namespace grainlab::contact {

// Restitution of a linear spring-dashpot with damping ratio gamma = c / (2 sqrt(m* k)).
double linear_restitution(double damping_ratio);

// Restitution of a Hertzian contact with dashpot factor D.
double hertz_restitution(double damping_factor);

// Inverses: the damping that gives restitution e. Throw InputError when e is below the
// smallest restitution the model reaches (see minimum_restitution).
double linear_damping_ratio(double restitution);
double hertz_damping_factor(double restitution);

enum class LawKind;
double minimum_restitution(LawKind law);

}  // namespace grainlab::contact
