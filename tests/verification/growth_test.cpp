// Radius growth (engine/radius_growth.hpp): particles placed at half size in a periodic box
// grow to full size under local damping. Their radii end exactly at their targets, so the
// solid fraction is the full-size one; the energy growth puts in (W_growth) keeps the balance
// closed to the integrator's second-order truncation; with no contacts W_growth is exactly
// the kinetic energy change of the mass change; and a simulation saved mid-growth continues
// bit for bit once restored. Measured: max |energy_error| below 2e-4 of the largest term
// (W_growth) for a growth over 3,000 steps at 0.2 x the estimate, falling as dt^2. Under
// gravity a growing gas falls with exactly g: each step's weight is its grown mass's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/lattice_packing.hpp"
#include "support/law_param.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using contact::LawKind;

// Full-size sample: solid fraction about 0.45 (below jamming) with overlapping neighbours, so
// growth has to push the particles apart; returned at half size with the full radii as targets.
struct HalfSizeSample {
    ParticleStore particles;
    boundary::PeriodicBox box;
    std::vector<double> targets;  // by particle id (the insertion order)
};

HalfSizeSample half_size_sample(double spacing_ratio, double speed) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 7;
    spec.spacing_ratio = spacing_ratio;
    spec.jitter_ratio = 0.3;
    spec.speed = speed;
    const auto full = testing::lattice_sample(spec);
    HalfSizeSample out;
    out.box = full.box;
    const auto& p = full.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        out.particles.add_sphere(p.position[i], 0.5 * p.radius[i], spec.density, 0, p.velocity[i]);
        out.targets.push_back(p.radius[i]);
    }
    return out;
}

double full_size_solid_volume(const std::vector<double>& targets) {
    double v = 0.0;
    for (double r : targets) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    return v;
}

struct GrowthRun {
    double worst_error = 0.0;  // max |energy_error| over the run / final largest term
    double final_error = 0.0;
    double peak_strain = 0.0;  // largest E_strain_n on the way
    energy::EnergyLedger ledger;
    std::vector<double> radius_by_id;
    double solid_fraction = 0.0;
};

engine::SimulationSettings settings_for(LawKind law, const ParticleStore& p, double fraction) {
    engine::SimulationSettings s;
    s.time_step = fraction * engine::estimate_time_step(law, {testing::grain({})}, p).stable;
    s.damping.local_coefficient = 0.7;
    return s;
}

// Grows over `growth_steps` steps of 0.2 / refinement x the estimate, then relaxes as long.
GrowthRun grow(LawKind law, int refinement, int growth_steps) {
    const auto sample = half_size_sample(2.1, 0.0);
    const auto s = settings_for(law, sample.particles, 0.2 / refinement);
    engine::Simulation sim(sample.particles, {testing::grain({})}, law, s, sample.box);
    const int steps = growth_steps * refinement;
    sim.set_growth(sample.targets, std::log(2.0) / (steps * s.time_step));
    GrowthRun run;
    for (int k = 0; k < 2 * steps + 10; ++k) {
        sim.step();
        run.worst_error = std::max(run.worst_error, std::abs(sim.ledger().error()));
        run.peak_strain = std::max(run.peak_strain, sim.ledger().E_strain_n);
    }
    EXPECT_FALSE(sim.growing());
    run.ledger = sim.ledger();
    run.final_error = std::abs(run.ledger.error()) / run.ledger.largest_term();
    run.worst_error /= run.ledger.largest_term();
    const auto& p = sim.particles();
    run.radius_by_id.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) run.radius_by_id[p.id[i]] = p.radius[i];
    run.solid_fraction = p.solid_volume() / sample.box.volume();
    return run;
}

class Growth : public ::testing::TestWithParam<LawKind> {};

TEST_P(Growth, HalfSizeGasGrowsToFullSizeWithAClosedBalance) {
    const auto sample = half_size_sample(2.1, 0.0);
    const GrowthRun run = grow(GetParam(), 1, 3000);
    // Radii reach their targets bit for bit.
    for (std::size_t id = 0; id < sample.targets.size(); ++id)
        ASSERT_EQ(run.radius_by_id[id], sample.targets[id]) << "particle " << id;
    const double expected = full_size_solid_volume(sample.targets) / sample.box.volume();
    EXPECT_NEAR(run.solid_fraction, expected, 1e-14 * expected);
    EXPECT_GT(expected, 0.4);
    EXPECT_GT(run.peak_strain, 0.0);  // growth pushed the particles apart through contacts
    EXPECT_GT(run.ledger.W_growth, 0.0);
    EXPECT_GT(run.ledger.E_damp_local, 0.0);
    EXPECT_LT(run.worst_error, 3e-4) << "W_growth " << run.ledger.W_growth << " J";
    std::printf("[ growth ] %s: W_growth %.4g J, E_damp_local %.4g J, final E_strain_n %.4g J, "
                "peak E_strain_n %.4g J, max |error| / largest %.3g\n",
                testing::LawName()({GetParam(), 0}).c_str(), run.ledger.W_growth,
                run.ledger.E_damp_local, run.ledger.E_strain_n, run.peak_strain, run.worst_error);
}

TEST_P(Growth, BalanceErrorIsSecondOrderInTheStep) {
    // Fast growth (600 steps), so that the truncation error stands well above round-off.
    const double coarse = grow(GetParam(), 1, 600).final_error;
    const double fine = grow(GetParam(), 2, 600).final_error;
    std::printf("[ growth ] %s: final |error| / largest %.3g at dt, %.3g at dt/2\n",
                testing::LawName()({GetParam(), 0}).c_str(), coarse, fine);
    EXPECT_NEAR(coarse / fine, 4.0, 1.0) << coarse << " vs " << fine;
}

TEST_P(Growth, WithoutContactsGrowthWorkIsTheKineticEnergyChange) {
    // A dilute moving gas (solid fraction 0.01 at full size) grown to 1.2 x half size: no
    // contact ever forms.
    const auto sample = half_size_sample(6.0, 0.5);
    engine::SimulationSettings s = settings_for(GetParam(), sample.particles, 0.2);
    engine::Simulation sim(sample.particles, {testing::grain({})}, GetParam(), s, sample.box);
    const double kinetic_before = sim.ledger().kinetic();
    sim.set_growth_factor(1.2, std::log(1.2) / (200 * s.time_step));
    for (int k = 0; k < 300; ++k) sim.step(true);
    EXPECT_EQ(sim.observation().contacts, 0u);
    EXPECT_FALSE(sim.growing());
    const auto& l = sim.ledger();
    const double change = l.kinetic() - kinetic_before;
    EXPECT_GT(change, 0.7 * kinetic_before);  // m grows by 1.2^3
    EXPECT_NEAR(l.W_growth, change, 1e-13 * l.kinetic());
    EXPECT_EQ(l.stored(), 0.0);
    EXPECT_LT(std::abs(l.error()), 1e-13 * l.largest_term());
}

TEST_P(Growth, UnderGravityAGrowingGasFallsWithG) {
    // The same gas falling while it grows: a step that grows radii starts its force sums
    // after the growth (engine/simulation.cpp), so each sphere's weight is that of its grown
    // mass and its velocity changes by exactly g dt per step (Verlet is exact for a constant
    // acceleration); a weight of the mass before the step's growth would fall short by
    // 3 rate dt of g dt in each of the 200 growing steps.
    const auto sample = half_size_sample(6.0, 0.5);
    engine::SimulationSettings s = settings_for(GetParam(), sample.particles, 0.2);
    s.damping.local_coefficient = 0.0;  // it would hold back the fall, the only unbalanced force
    const Vec3 g{0.0, 0.0, -9.81};
    s.gravity = g;
    engine::Simulation sim(sample.particles, {testing::grain({})}, GetParam(), s, sample.box);
    sim.set_growth_factor(1.2, std::log(1.2) / (200 * s.time_step));
    const int steps = 300;
    for (int k = 0; k < steps; ++k) sim.step(true);
    EXPECT_EQ(sim.observation().contacts, 0u);
    EXPECT_FALSE(sim.growing());
    const auto& p = sim.particles();
    const double fall = std::abs(g.z) * steps * s.time_step;  // |g| t
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 start = sample.particles.velocity[p.id[i]];
        EXPECT_EQ(p.velocity[i].x, start.x) << "particle " << p.id[i];
        EXPECT_EQ(p.velocity[i].y, start.y) << "particle " << p.id[i];
        ASSERT_NEAR(start.z - p.velocity[i].z, fall, 1e-9 * fall) << "particle " << p.id[i];
    }
    const auto& l = sim.ledger();
    EXPECT_GT(l.W_gravity, 0.0);
    EXPECT_LT(std::abs(l.error()), 1e-12 * l.largest_term());
}

TEST(GrowthInput, ShrinkingAndBadRatesAreRefused) {
    const auto sample = half_size_sample(2.1, 0.0);
    const auto s = settings_for(LawKind::linear, sample.particles, 0.2);
    engine::Simulation sim(sample.particles, {testing::grain({})}, LawKind::linear, s, sample.box);
    std::vector<double> smaller = sample.targets;
    smaller[3] = 0.99 * sample.particles.radius[3];
    EXPECT_THROW(sim.set_growth(smaller, 1.0), InputError);
    EXPECT_THROW(sim.set_growth(sample.targets, 0.0), InputError);
    EXPECT_THROW(sim.set_growth_factor(0.5, 1.0), InputError);
    EXPECT_THROW(sim.set_growth_factor(1e3, 1.0), InputError);  // outgrows the periodic box
    EXPECT_FALSE(sim.growing());
}

// Everything a continuation depends on, compared bit for bit.
void expect_same_state(const engine::Simulation& a, const engine::Simulation& b) {
    const auto& p = a.particles();
    const auto& q = b.particles();
    ASSERT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_EQ(p.id[i], q.id[i]);
        ASSERT_EQ(p.radius[i], q.radius[i]);
        ASSERT_EQ(p.mass(i), q.mass(i));
        ASSERT_EQ(p.position[i], q.position[i]);
        ASSERT_EQ(p.velocity[i], q.velocity[i]);
        ASSERT_EQ(p.angular_velocity[i], q.angular_velocity[i]);
    }
    const auto va = a.ledger().values(), vb = b.ledger().values();
    for (std::size_t k = 0; k < va.size(); ++k)
        EXPECT_EQ(va[k], vb[k]) << energy::EnergyLedger::column_names[k];
}

// With the law's force at onset and with the onset forces (contact_onset = "balanced",
// whose changed forces are part of the saved state).
TEST_P(Growth, StateSavedMidGrowthRestoresBitForBit) {
    for (const bool onset_forces : {false, true}) {
        SCOPED_TRACE(onset_forces ? "balanced onsets" : "law's force at onset");
        const auto sample = half_size_sample(2.1, 0.0);
        auto s = settings_for(GetParam(), sample.particles, 0.2);
        s.onset_forces = onset_forces;
        engine::Simulation sim(sample.particles, {testing::grain({})}, GetParam(), s, sample.box);
        sim.set_growth(sample.targets, std::log(2.0) / (1000 * s.time_step));
        for (int k = 0; k < 600; ++k) sim.step();
        ASSERT_TRUE(sim.growing());
        std::stringstream saved;
        sim.save_state(saved);
        const std::string bytes = saved.str();

        std::istringstream for_particles(bytes), for_state(bytes);
        engine::Simulation restored(
            engine::Simulation::particles_of_state(for_particles, "saved", {testing::grain({})}),
            {testing::grain({})}, GetParam(), s, sample.box);
        restored.restore_state(for_state, "saved");
        std::stringstream again;
        restored.save_state(again);
        EXPECT_EQ(again.str(), bytes);  // the restored state is the saved one

        for (int k = 0; k < 600; ++k) {
            sim.step();
            restored.step();
        }
        EXPECT_FALSE(sim.growing());
        expect_same_state(sim, restored);
    }
}

INSTANTIATE_TEST_SUITE_P(BothLaws, Growth, testing::both_laws, testing::LawName());

}  // namespace
}  // namespace grainlab
