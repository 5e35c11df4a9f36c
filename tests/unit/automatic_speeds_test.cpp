// Servo caps given as "auto" (lab/automatic_speeds.hpp): a wall's max_speed and the cell's
// max_strain_rate are those of the target inertia number at the servo's target stress,
// against the closed form on spheres of one size (d50 = their diameter exactly), and the
// inertia number of the resulting strain rate is the target (analysis/inertia_number.hpp).
#include "grainlab/lab/automatic_speeds.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/analysis/inertia_number.hpp"
#include "support/property_fixtures.hpp"
#include "support/test_materials.hpp"

namespace grainlab::lab {
namespace {

constexpr double r = 0.5e-3, density = 2650.0;

// A column of five spheres along z (extent 10 r = 5 mm) with a servo plane wall on top, a
// second wall without a servo, and a cylinder servo of radius 3 mm.
engine::Simulation column(bool automatic) {
    ParticleStore p;
    for (int k = 0; k < 5; ++k) p.add_sphere({0, 0, (2 * k + 1) * r}, r, density, 0);
    const std::vector<contact::Material> materials = testing::grain_and_frictionless_wall({});
    boundary::PlaneWall top = testing::plane_wall("top", {0, 0, 10 * r}, {0, 0, -1}, {}, 1);
    top.servo.active = true;
    top.servo.target_stress = 4e5;
    top.servo.automatic_speed = automatic;
    boundary::CylinderWall side("side", {0, 0, 0}, 3e-3, 0.0, 1);
    side.servo.active = true;
    side.servo.target_stress = 1e5;
    side.servo.automatic_speed = automatic;
    engine::SimulationSettings s;
    s.time_step = 1e-8;
    return engine::Simulation(p, materials, contact::LawKind::hertz_mindlin, s, std::nullopt,
                              {top, testing::plane_wall("floor", {0, 0, 0}, {0, 0, 1}, {}, 1)},
                              {side});
}

TEST(AutomaticSpeeds, AWallMovesAtTheInertiaNumbersStrainRateOverTheSampleLength) {
    engine::Simulation sim = column(true);
    const auto set = set_automatic_servo_speeds(sim, 1e-2);
    // 1e-2 x sqrt(4e5 / 2650) / 1e-3 = 122.86 /s over 5 mm: 0.6143 m/s.
    const double top = 1e-2 * std::sqrt(4e5 / density) / (2 * r) * (10 * r);
    EXPECT_NEAR(sim.walls()[0].servo.max_speed, top, 1e-12 * top);
    EXPECT_NEAR(top, 0.61430, 1e-5);
    EXPECT_DOUBLE_EQ(set.at("top").get<double>(), sim.walls()[0].servo.max_speed);
    // The cylinder strains the sample radially over its radius, at its own target stress.
    const double side = 1e-2 * std::sqrt(1e5 / density) / (2 * r) * 3e-3;
    EXPECT_NEAR(sim.cylinders()[0].servo.max_speed, side, 1e-12 * side);
    EXPECT_FALSE(set.contains("floor"));  // no servo
    // The strain rate the top wall imposes alone has the target inertia number.
    EXPECT_NEAR(analysis::inertia_number(top / (10 * r), 2 * r, density, 4e5), 1e-2, 1e-14);
}

TEST(AutomaticSpeeds, AGivenSpeedIsKept) {
    engine::Simulation sim = column(false);
    const double given = sim.walls()[0].servo.max_speed;
    EXPECT_TRUE(set_automatic_servo_speeds(sim, 1e-2).empty());
    EXPECT_EQ(sim.walls()[0].servo.max_speed, given);
}

TEST(AutomaticSpeeds, TheCellsRateCapIsTheInertiaNumbersStrainRate) {
    const engine::Simulation sim = column(false);
    boundary::CellLoading loading;
    loading.automatic_max_strain_rate = true;
    set_automatic_strain_rate(sim, loading, 1e5, 5e-3);
    EXPECT_NEAR(loading.max_strain_rate, 5e-3 * std::sqrt(1e5 / density) / (2 * r), 1e-12);
    boundary::CellLoading given;
    set_automatic_strain_rate(sim, given, 1e5, 5e-3);
    EXPECT_EQ(given.max_strain_rate, boundary::CellLoading{}.max_strain_rate);
}

}  // namespace
}  // namespace grainlab::lab
