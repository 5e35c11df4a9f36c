// The onset forces of [simulation] contact_onset = "balanced" (engine/contact_onset.hpp,
// docs/theory/energy-ledger.md, "Contacts that start or end within a step"), against the
// closed forms of an elastic collision: no damping, no friction, so the kinetic energy after
// the collision equals the one before and the ledger's error is the integrator's alone.
//  - Two equal spheres, linear law, head-on and at an offset of half the contact distance,
//    at 0.2, 0.1 and 0.05 of the time-step estimate: with the law's force a collision gains
//    or loses up to a few 1e-3 of its kinetic energy (the kink of the force at zero overlap:
//    measured 2.3e-3, -5.1e-4, 6.7e-4 head-on, not a smooth function of the step, since it
//    depends on where the contact starts within a step); with the onset forces the balance
//    closes to round-off (measured below 5e-13 of the kinetic energy), the kinetic energy
//    after the collision equals the one before to 1e-12, and momentum is kept to round-off.
//  - A sphere dropped onto a plane wall under gravity bounces 20 times: the law's force
//    leaves -0.17 of the largest ledger term, the onset forces 1.1e-9 (measured), the wall's
//    side an infinite mass and gravity among the forces of the coming drift.
//  - Hertz: the force has no kink (F ~ a^3/2), so the onset error is smaller and the rest of
//    the collision (the trapezoidal rule on a curved force) is not the onset forces' to
//    remove; they take away the onset's share: measured -6.1e-5 -> 3.3e-5 of the kinetic
//    energy, head-on at 0.2 of the step estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using contact::LawKind;

struct Collision {
    double error;           // ledger error after the collision / initial kinetic energy
    double kinetic_change;  // (E_kin after - before) / before
    double momentum;        // |total momentum after - before| / |m v|
};

// Two spheres of 1 mm approaching at 0.1 m/s each, `offset` of the contact distance apart
// across the line of approach, run until well after the collision.
Collision collide(LawKind law, double offset, double step_fraction, bool balanced) {
    const double r = 1e-3, v = 0.1;
    ParticleStore p;
    p.add_sphere({-1.5 * r, 0, 0}, r, 7800.0, 0, {v, 0, 0});
    p.add_sphere({1.5 * r, offset * 2.0 * r, 0}, r, 7800.0, 0, {-v, 0, 0});
    const std::vector<contact::Material> materials{
        testing::grain({.shear_modulus = 1e9, .friction = 0.0, .normal_stiffness = 1e6,
                        .shear_stiffness = 1e6})};
    engine::SimulationSettings s;
    s.time_step = step_fraction * engine::estimate_time_step(law, materials, p).stable;
    s.onset_forces = balanced;
    engine::Simulation sim(p, materials, law, s);
    const double before = sim.ledger().kinetic();
    const int steps = static_cast<int>(std::ceil(4.0 * r / v / s.time_step));
    for (int k = 0; k < steps; ++k) sim.step();
    const auto& q = sim.particles();
    EXPECT_GT(norm(q.position[1] - q.position[0]), 2.0 * r);  // apart again
    const Vec3 momentum = q.velocity[0] * q.mass(0) + q.velocity[1] * q.mass(1);
    return {sim.ledger().error() / before, sim.ledger().kinetic() / before - 1.0,
            norm(momentum) / (q.mass(0) * v)};
}

TEST(ContactOnset, ElasticCollisionOfTwoSpheresClosesToRoundOff) {
    for (const double offset : {0.0, 0.5})
        for (const double fraction : {0.2, 0.1, 0.05}) {
            SCOPED_TRACE(fmt::format("offset {}, step {}", offset, fraction));
            const Collision law = collide(LawKind::linear, offset, fraction, false);
            const Collision balanced = collide(LawKind::linear, offset, fraction, true);
            std::printf("[ onset ] offset %.1f, step %.2f: error %.3g with the law's force, "
                        "%.3g balanced\n", offset, fraction, law.error, balanced.error);
            EXPECT_LT(std::abs(balanced.error), 1e-12);
            EXPECT_LT(std::abs(balanced.kinetic_change), 1e-12);
            EXPECT_LT(balanced.momentum, 1e-12);
        }
    // The kink the onset forces remove: the law's force leaves a visible error.
    EXPECT_GT(std::abs(collide(LawKind::linear, 0.0, 0.2, false).error), 1e-4);
}

TEST(ContactOnset, HertzCollisionLosesTheOnsetsShare) {
    const Collision law = collide(LawKind::hertz_mindlin, 0.0, 0.2, false);
    const Collision balanced = collide(LawKind::hertz_mindlin, 0.0, 0.2, true);
    std::printf("[ onset ] Hertz head-on at 0.2 of the step: error %.3g with the law's force, "
                "%.3g balanced\n", law.error, balanced.error);
    EXPECT_LT(std::abs(balanced.error), std::abs(law.error));
    EXPECT_LT(balanced.momentum, 1e-12);
}

// A steel sphere dropped from 1 mm onto a floor, linear law, no damping: 20 bounces.
double bouncing_error(bool balanced) {
    const double r = 1e-3;
    ParticleStore p;
    p.add_sphere({0, 0, 2.0 * r}, r, 7800.0, 0);
    const std::vector<contact::Material> materials{
        testing::grain({.friction = 0.0, .normal_stiffness = 1e6, .shear_stiffness = 1e6})};
    engine::SimulationSettings s;
    s.time_step = 0.2 * engine::estimate_time_step(LawKind::linear, materials, p).stable;
    s.gravity = {0, 0, -9.81};
    s.onset_forces = balanced;
    const boundary::PlaneWall floor("floor", {0, 0, 0}, {0, 0, 1});
    engine::Simulation sim(p, materials, LawKind::linear, s, std::nullopt, {floor});
    const double fall = std::sqrt(2.0 * r / 9.81);  // one bounce takes 2 fall times
    const int steps = static_cast<int>(20 * 2.0 * fall / s.time_step);
    for (int k = 0; k < steps; ++k) sim.step();
    return sim.ledger().error() / sim.ledger().largest_term();
}

TEST(ContactOnset, BouncesOnAWallUnderGravityCloseToRoundOff) {
    const double law = bouncing_error(false), balanced = bouncing_error(true);
    std::printf("[ onset ] 20 bounces on a floor: error %.3g with the law's force, %.3g "
                "balanced\n", law, balanced);
    EXPECT_LT(std::abs(balanced), 1e-8);
    EXPECT_GT(std::abs(law), 1e-2);
}

}  // namespace
}  // namespace grainlab
