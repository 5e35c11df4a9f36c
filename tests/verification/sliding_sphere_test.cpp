// Issue test 4: a sphere launched sliding without spin on a frictional wall under gravity
// ends rolling at 5/7 of its initial speed, having dissipated m v0^2 / 7 by friction; in 2D
// (issue 21) a disc, of inertia m r^2 / 2, at 2/3, having dissipated m v0^2 / 6, its motion
// staying exactly in the plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

// The disc slides on a floor of normal +y under gravity -y: the friction mu m g decelerates
// it and spins it up until v = -omega_z r, at v0 / (1 + I / (m r^2)) = 2/3 v0; the kinetic
// energy falls from m v0^2 / 2 to m v0^2 / 3, the sixth that friction took.
TEST(SlidingDisc, EndsRollingAtTwoThirdsInThePlane) {
    contact::Material grain;
    grain.friction = 0.4;
    grain.normal_stiffness = grain.shear_stiffness = 2e5;  // N/m per metre of thickness
    contact::Material floor_material = grain;
    floor_material.name = "floor";
    const std::vector<contact::Material> materials{grain, floor_material};
    const double r = 1e-3, v0 = 0.05, g = 9.81;
    const double density = 2650.0;  // kg/m3 over the unit thickness: 2650 kg/m2
    ParticleStore p;
    p.discs = true;
    p.add_sphere({0, r, 0}, r, density, 0);
    engine::SimulationSettings s;
    s.dimension = 2;
    s.gravity = {0, -g, 0};
    s.time_step = 0.05 * engine::estimate_time_step(contact::LawKind::linear, materials, p).stable;
    const std::vector<boundary::PlaneWall> floor{{"floor", {0, 0, 0}, {0, 1, 0}, {}, 1, {}}};
    {
        engine::SimulationSettings settle = s;
        settle.damping.local_coefficient = 0.7;
        engine::Simulation pre(p, materials, contact::LawKind::linear, settle, std::nullopt, floor);
        for (int k = 0; k < 20000; ++k) pre.step();
        p.position[0] = pre.particles().position[0];
    }
    p.velocity[0] = {v0, 0, 0};
    engine::Simulation sim(p, materials, contact::LawKind::linear, s, std::nullopt, floor);
    const double m = sim.particles().mass(0);
    EXPECT_DOUBLE_EQ(m, density * std::numbers::pi * r * r);
    EXPECT_DOUBLE_EQ(sim.particles().inertia(0), 0.5 * m * r * r);
    // Sliding lasts v0 / (3 mu g); run three times that. Once it sticks, the tangential
    // spring swings v and omega r about the rolling speed in opposition (about 70 steps a
    // period here), so both are averaged over the last 400 steps; the angular momentum
    // about the contact point, m v a - I omega_z = m v0 a, holds at every step, a = r - alpha/2
    // the lever arm of the contact at mid-overlap (contact-laws.md).
    const double sliding_time = v0 / (3.0 * grain.friction * g);
    const long steps = static_cast<long>(3.0 * sliding_time / s.time_step);
    double v_sum = 0.0, spin_sum = 0.0;
    const long averaged = 400;
    for (long k = 0; k < steps; ++k) {
        sim.step();
        if (k < steps - averaged) continue;
        v_sum += sim.particles().velocity[0].x;
        spin_sum += -sim.particles().angular_velocity[0].z * r;
    }
    const auto& q = sim.particles();
    EXPECT_NEAR(v_sum / averaged / (2.0 / 3.0 * v0), 1.0, 0.005);
    EXPECT_NEAR(spin_sum / averaged / (2.0 / 3.0 * v0), 1.0, 0.005);  // rolling
    ASSERT_GT(steps, 2 * averaged);
    const double arm = r - 0.5 * (r - q.position[0].y);
    EXPECT_NEAR(q.velocity[0].x - sim.particles().inertia(0) / (m * arm) * q.angular_velocity[0].z,
                v0, 1e-6 * v0);
    // In the plane, exactly.
    EXPECT_EQ(q.position[0].z, 0.0);
    EXPECT_EQ(q.velocity[0].z, 0.0);
    EXPECT_EQ(q.angular_velocity[0].x, 0.0);
    EXPECT_EQ(q.angular_velocity[0].y, 0.0);
    const auto& l = sim.ledger();
    EXPECT_NEAR(l.E_friction / (m * v0 * v0 / 6.0), 1.0, 0.005);
    EXPECT_LT(std::abs(l.error()) / l.largest_term(), 1e-6);
}

}  // namespace
}  // namespace grainlab
