// What the servo on radius growth reads and does (engine/simulation.hpp, growth_response and
// set_growth_rate; lab/growth_stage.hpp): on a dense, overlapping periodic packing,
//  - the mean stress it reads is the Love-Weber one, and its stiffness K_g is the change of
//    that stress per unit relative growth of every radius at fixed centres: for the linear
//    law the mean stress is linear in the growth, so a finite difference over 1e-7 gives it
//    to 1e-6 (measured 1e-9); for Hertz within 3 % (K_g leaves out the growth of R* at a
//    fixed overlap, whose share is delta / (6 r), 1.7 % at these 10 % overlaps: 2.2 %
//    measured);
//  - a negative rate shrinks the particles back to their radius at the start of the growth,
//    bit for bit, and no further, the balance as closed as in a growth (1.5e-4 of the
//    largest term measured; growth_test.cpp asserts 3e-4).
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/lattice_packing.hpp"
#include "support/law_param.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using contact::LawKind;

// spacing / mean radius: 1.9 overlaps neighbours by about 5 % of the radius.
testing::LatticeSample packing(double spacing_ratio) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 6;
    spec.spacing_ratio = spacing_ratio;
    spec.jitter_ratio = 0.02;
    return testing::lattice_sample(spec);
}

engine::SimulationSettings settings_for(LawKind law, const ParticleStore& p) {
    engine::SimulationSettings s;
    s.time_step = 0.2 * engine::estimate_time_step(law, {testing::grain({})}, p).stable;
    s.damping.local_coefficient = 0.7;
    return s;
}

class GrowthServo : public ::testing::TestWithParam<LawKind> {};

TEST_P(GrowthServo, StiffnessIsTheFixedCentreDerivativeOfTheMeanStress) {
    const auto sample = packing(1.9);
    const auto s = settings_for(GetParam(), sample.particles);
    const engine::Simulation sim(sample.particles, {testing::grain({})}, GetParam(), s, sample.box);
    const auto response = sim.growth_response();
    ASSERT_TRUE(response.has_value());
    const auto& o = sim.observation();
    EXPECT_NEAR(response->mean_stress, (o.stress[0] + o.stress[4] + o.stress[8]) / 3.0,
                1e-12 * response->mean_stress);
    ASSERT_GT(response->mean_stress, 0.0);

    const double eps = 1e-7;
    ParticleStore grown = sample.particles;
    for (double& r : grown.radius) r *= 1.0 + eps;
    const engine::Simulation bigger(grown, {testing::grain({})}, GetParam(), s, sample.box);
    ASSERT_EQ(bigger.observation().contacts, o.contacts);
    const double derivative = (bigger.growth_response()->mean_stress - response->mean_stress) / eps;
    const double tolerance = GetParam() == LawKind::linear ? 1e-6 : 3e-2;
    EXPECT_NEAR(response->stiffness, derivative, tolerance * derivative)
        << "K_g " << response->stiffness << " Pa, finite difference " << derivative << " Pa";
    EXPECT_GT(response->stiffness, 10.0 * response->mean_stress);  // stiff against its stress
}

TEST_P(GrowthServo, ANegativeRateShrinksBackToTheStartRadiusAndNoFurther) {
    // Gaps between the neighbours at the start: growing 4 % closes many, shrinking opens them.
    const auto sample = packing(2.25);
    const auto s = settings_for(GetParam(), sample.particles);
    engine::Simulation sim(sample.particles, {testing::grain({})}, GetParam(), s, sample.box);
    ASSERT_EQ(sim.observation().contacts, 0u);
    const double rate = 0.04 / (400 * s.time_step);  // 4 % in 400 steps
    sim.set_growth_factor(1.1, rate);
    for (int k = 0; k < 400; ++k) sim.step();
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
        ASSERT_GT(p.radius[i], sample.particles.radius[p.id[i]] * 1.039);
    const double stored = sim.ledger().stored();
    EXPECT_GT(stored, 0.0);  // contacts closed
    sim.set_growth_rate(-rate);
    ASSERT_TRUE(sim.growing());
    for (int k = 0; k < 800; ++k) sim.step(k == 799);
    EXPECT_FALSE(sim.growing());
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_EQ(p.radius[i], sample.particles.radius[p.id[i]]) << "particle " << p.id[i];
        ASSERT_EQ(sim.growth().start_radius(p.id[i]), sample.particles.radius[p.id[i]]);
    }
    const auto& l = sim.ledger();
    std::printf("[ growth ] %s: W_growth %.4g J, largest stored %.4g J, error %.3g J (%.3g of the "
                "largest term)\n",
                testing::LawName()({GetParam(), 0}).c_str(), l.W_growth, stored, l.error(),
                l.error() / l.largest_term());
    EXPECT_LT(std::abs(l.error()), 3e-4 * l.largest_term())
        << "error " << l.error() << " J, W_growth " << l.W_growth << " J";
}

INSTANTIATE_TEST_SUITE_P(BothLaws, GrowthServo, testing::both_laws, testing::LawName());

}  // namespace
}  // namespace grainlab
