// Issue test 4: a sphere launched sliding without spin on a frictional wall under gravity
// ends rolling at 5/7 of its initial speed, having dissipated m v0^2 / 7 by friction.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"
#include "support/law_param.hpp"
#include "grainlab/engine/time_step.hpp"

namespace grainlab {
namespace {

class SlidingSphere : public ::testing::TestWithParam<contact::LawKind> {};

TEST_P(SlidingSphere, EndsRollingAtFiveSevenths) {
    contact::Material grain, floor_material;
    grain.friction = 0.4;
    grain.normal_stiffness = grain.shear_stiffness = 2e5;
    floor_material = grain;
    floor_material.name = "floor";
    const double r = 1e-3, v0 = 0.05, g = 9.81;
    const std::vector<contact::Material> materials{grain, floor_material};
    ParticleStore p;
    p.add_sphere({0, 0, r}, r, 2650, 0);
    // Start at the static overlap so that the sphere does not bounce.
    engine::SimulationSettings s;
    s.gravity = {0, 0, -g};
    s.time_step = 0.05 * engine::estimate_time_step(GetParam(), materials, p).stable;
    s.damping.viscous_rate = 0.0;
    {
        // Find the equilibrium height: settle with strong local damping first.
        engine::SimulationSettings settle = s;
        settle.damping.local_coefficient = 0.7;
        engine::Simulation pre(p, materials, GetParam(), settle, std::nullopt,
                               {{"floor", {0, 0, 0}, {0, 0, 1}, {}, 1, {}}});
        for (int k = 0; k < 20000; ++k) pre.step();
        p.position[0] = pre.particles().position[0];
    }
    p.velocity[0] = {v0, 0, 0};
    engine::Simulation sim(p, materials, GetParam(), s, std::nullopt,
                           {{"floor", {0, 0, 0}, {0, 0, 1}, {}, 1, {}}});
    const double m = sim.particles().mass(0);
    // Sliding lasts 2 v0 / (7 mu g); run three times that.
    const double sliding_time = 2.0 * v0 / (7.0 * grain.friction * g);
    const long steps = static_cast<long>(3.0 * sliding_time / s.time_step);
    for (long k = 0; k < steps; ++k) sim.step();
    const auto& q = sim.particles();
    EXPECT_NEAR(q.velocity[0].x / (5.0 / 7.0 * v0), 1.0, 0.005);
    EXPECT_NEAR(q.angular_velocity[0].y * r / (5.0 / 7.0 * v0), 1.0, 0.005);  // rolling
    const auto& l = sim.ledger();
    EXPECT_NEAR(l.E_friction / (m * v0 * v0 / 7.0), 1.0, 0.005);
    EXPECT_LT(std::abs(l.error()) / l.largest_term(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, SlidingSphere, testing::both_laws, testing::LawName());

}  // namespace
}  // namespace grainlab
