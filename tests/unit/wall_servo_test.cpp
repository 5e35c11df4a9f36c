// The stress servo's rule (boundary/wall_motion.hpp; docs/theory/boundaries.md, "Stress servo")
// against a wall pressing a spring-dashpot of stiffness k and coefficient c: the force a step
// after moving at v is k x + c v. With the dashpot in the gain the error falls by the factor
// (1 - relaxation) each step; the classical rule, blind to it, overshoots and swings.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/boundary/wall_motion.hpp"

namespace grainlab::boundary {
namespace {

// The largest |F - F_target| / F_target over the last of `steps` steps, from rest at x = 0.
double error_after(const WallServo& servo, double k, double c, double dt, bool dashpot_known,
                   int steps, double* first_ratio = nullptr) {
    const double target = 100.0;
    double x = 0.0, v = 0.0, force = 0.0, last_error = target;
    for (int n = 0; n < steps; ++n) {
        v = servo.speed(force, target, k, dt, dashpot_known ? c : 0.0, v);
        x += v * dt;
        force = k * x + c * v;
        const double error = std::abs(force - target);
        if (n == 1 && first_ratio) *first_ratio = error / last_error;
        last_error = error;
    }
    return last_error / target;
}

TEST(WallServo, TheDashpotInTheGainTakesTheShareOfTheErrorEachStep) {
    WallServo servo;
    servo.relaxation = 0.5;
    servo.max_speed = 1e9;  // no cap
    const double k = 1e6, dt = 1.94e-5, c = 2.2 * k * dt;
    double ratio = 0.0;
    EXPECT_LT(error_after(servo, k, c, dt, true, 60, &ratio), 1e-15);
    EXPECT_NEAR(ratio, 0.5, 1e-12);  // (1 - relaxation) a step
    // Blind to the dashpot the rule's gain is relaxation (1 + c / k dt) = 1.6: it swings.
    EXPECT_GT(error_after(servo, k, c, dt, false, 60), 1.0);
    // Without a dashpot the two rules are one: beta = 1 puts the wall on target in a step.
    servo.relaxation = 1.0;
    EXPECT_LT(error_after(servo, k, 0.0, dt, true, 2), 1e-14);
    EXPECT_EQ(servo.speed(40.0, 100.0, k, dt, 0.0, 3.0), 60.0 / (k * dt));
}

}  // namespace
}  // namespace grainlab::boundary
