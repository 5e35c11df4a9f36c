// Particle removal (Simulation::remove_particles, paper 003's "sugar substitution"): removing
// particles from a settled, prestressed packing books the kinetic energy of the removed
// particles and the strain energy of their contacts in E_removed, so energy_error is the same
// just after the removal as just before (to round-off); the count and solid volume drop as
// requested, and the packing re-equilibrates looser. Removing a fifth of a prestressed packing
// releases it violently, so the error of the re-equilibration is the integrator's truncation
// of a violent relaxation (energy_balance_test.cpp): it falls as dt^2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "grainlab/prep/particle_selection.hpp"
#include "support/lattice_packing.hpp"
#include "support/law_param.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using contact::LawKind;

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

struct RemovalRun {
    double error_change = 0.0;     // |energy_error after - before| at the removal, J
    double largest_term = 0.0;     // just after the removal
    double worst_after = 0.0;      // max |energy_error change| / largest term while re-settling
};

RemovalRun run_removal(LawKind law, double step_fraction, int settle_steps) {
    // Solid fraction 0.66, above random close packing: a jammed, prestressed packing.
    testing::LatticeSpec spec;
    spec.cells_per_side = 8;
    spec.spacing_ratio = 1.86;
    spec.jitter_ratio = 0.05;
    const auto sample = testing::lattice_sample(spec);
    const std::vector<contact::Material> materials{testing::grain({})};
    engine::SimulationSettings s;
    s.time_step = step_fraction * engine::estimate_time_step(law, materials, sample.particles).stable;
    s.damping.local_coefficient = 0.7;
    engine::Simulation sim(sample.particles, materials, law, s, sample.box);
    for (int k = 0; k < settle_steps; ++k) sim.step(k + 1 == settle_steps);
    const double void_ratio_before = sim.observation().void_ratio;
    const std::size_t n = sim.particles().size();
    const double solid_before = sim.particles().solid_volume();

    const auto ids = prep::random_particle_ids(sim.particles(), prep::selection_count(sim.particles().size(), 0.2), 11);
    EXPECT_EQ(ids.size(), std::size_t(std::llround(0.2 * n)));
    double removed_volume = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (std::find(ids.begin(), ids.end(), sim.particles().id[i]) != ids.end())
            removed_volume += sphere_volume(sim.particles().radius[i]);

    const energy::EnergyLedger before = sim.ledger();
    sim.remove_particles(ids);
    const energy::EnergyLedger& after = sim.ledger();
    const double change = std::max({std::abs(after.E_removed - before.E_removed),
                                    std::abs(after.stored() - before.stored()),
                                    std::abs(after.kinetic() - before.kinetic())});
    EXPECT_GT(after.E_removed, 0.0);
    EXPECT_LT(std::abs(after.error() - before.error()), 1e-12 * change)
        << "error " << before.error() << " -> " << after.error() << " J; E_removed "
        << after.E_removed << " J";
    std::printf("[ removal ] %s, dt = %.2g x estimate: E_removed %.6g J (%.3g of the stored "
                "energy), error change %.3g J = %.3g of the largest term change\n",
                testing::LawName()({law, 0}).c_str(), step_fraction, after.E_removed,
                after.E_removed / before.stored(), after.error() - before.error(),
                std::abs(after.error() - before.error()) / change);
    RemovalRun run{std::abs(after.error() - before.error()), after.largest_term(), 0.0};
    const double error_at_removal = after.error();

    EXPECT_EQ(sim.particles().size(), n - ids.size());
    EXPECT_NEAR(sim.particles().solid_volume(), solid_before - removed_volume,
                1e-12 * solid_before);
    for (const ParticleId id : ids)
        EXPECT_EQ(std::count(sim.particles().id.begin(), sim.particles().id.end(), id), 0);

    for (int k = 0; k < settle_steps; ++k) {
        sim.step(k + 1 == settle_steps);
        run.worst_after =
            std::max(run.worst_after, std::abs(sim.ledger().error() - error_at_removal) /
                                          sim.ledger().largest_term());
    }
    EXPECT_GT(sim.observation().void_ratio, void_ratio_before);
    return run;
}

class Removal : public ::testing::TestWithParam<LawKind> {};

TEST_P(Removal, BalanceStaysClosedAcrossTheRemoval) {
    const RemovalRun coarse = run_removal(GetParam(), 0.2, 3000);
    EXPECT_LT(coarse.error_change, 1e-12 * coarse.largest_term);
    const RemovalRun fine = run_removal(GetParam(), 0.1, 6000);
    std::printf("[ removal ] re-settling: max |error change| / largest %.3g at dt, %.3g at dt/2\n",
                coarse.worst_after, fine.worst_after);
    EXPECT_NEAR(coarse.worst_after / fine.worst_after, 4.0, 1.0);
    EXPECT_LT(coarse.worst_after, 3e-2);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, Removal, testing::both_laws, testing::LawName());

TEST(ParticleSelection, RandomIsDeterministicAndSmallestComeFirst) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 5;
    spec.radius_spread = 0.3;
    auto p = testing::lattice_sample(spec).particles;
    const std::size_t count = prep::selection_count(p.size(), 0.3);
    EXPECT_EQ(count, 38u);  // round(0.3 x 125)
    const auto a = prep::random_particle_ids(p, count, 5);
    EXPECT_EQ(a.size(), count);
    EXPECT_EQ(prep::random_particle_ids(p, count, 5), a);
    EXPECT_NE(prep::random_particle_ids(p, count, 6), a);
    // The choice follows the ids, not the storage order.
    std::vector<std::size_t> reversed(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) reversed[k] = p.size() - 1 - k;
    ParticleStore q = p;
    q.permute(reversed);
    EXPECT_EQ(prep::random_particle_ids(q, count, 5), a);

    const auto small = prep::smallest_particle_ids(p, 25);
    ASSERT_EQ(small.size(), 25u);
    double largest_removed = 0.0, smallest_kept = 1.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool removed = std::find(small.begin(), small.end(), p.id[i]) != small.end();
        if (removed) largest_removed = std::max(largest_removed, p.radius[i]);
        else smallest_kept = std::min(smallest_kept, p.radius[i]);
    }
    EXPECT_LE(largest_removed, smallest_kept);
    EXPECT_THROW(prep::selection_count(p.size(), 1.5), InputError);
    EXPECT_THROW(prep::random_particle_ids(p, p.size() + 1, 1), InputError);
    EXPECT_THROW(prep::smallest_particle_ids(p, p.size() + 1), InputError);
    EXPECT_TRUE(prep::random_particle_ids(p, 0, 1).empty());
}

TEST(Removal, UnknownOrRepeatedIdsAreRefused) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 4;
    const auto sample = testing::lattice_sample(spec);
    engine::SimulationSettings s;
    s.time_step = 1e-7;
    engine::Simulation sim(sample.particles, {testing::grain({})}, LawKind::linear, s, sample.box);
    const std::vector<ParticleId> unknown{3, 1000}, twice{2, 2};
    EXPECT_THROW(sim.remove_particles(unknown), InputError);
    EXPECT_THROW(sim.remove_particles(twice), InputError);
    EXPECT_EQ(sim.particles().size(), 64u);
}

}  // namespace
}  // namespace grainlab
