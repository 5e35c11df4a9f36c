// The per-pair friction record that the dissipation roses read (paper 002, eq 30): in an
// oblique frictional impact of two spheres, the only contact of the run, the pair's record
// equals the ledger's frictional dissipation throughout the contact (the same increments,
// eq 29, summed in the same order), and returns to zero when the spheres separate (the
// contact, not the ledger, forgets it).
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"

namespace grainlab {
namespace {

TEST(PairFrictionRecord, FollowsTheLedgerThroughAnObliqueImpact) {
    contact::Material m;
    m.density = 2650.0;
    m.shear_modulus = 29e9;
    m.poisson_ratio = 0.2;
    m.friction = 0.1;  // low enough that the contact slides for most of the impact
    const double r = 1e-3, gap = 1e-6;
    ParticleStore p;
    // Approach 0.5 m/s along x, 1 m/s of tangential relative velocity along y.
    p.add_sphere({-r - gap, 0, 0}, r, m.density, 0, {0.25, 0.5, 0});
    p.add_sphere({r + gap, 0, 0}, r, m.density, 0, {-0.25, -0.5, 0});
    engine::SimulationSettings s;
    s.time_step = 2e-9;
    engine::Simulation sim(p, {m}, contact::LawKind::hertz_mindlin, s);
    sim.track_pair_friction(true);

    bool touched = false, separated = false;
    double worst = 0.0;
    for (int k = 0; k < 20000 && !separated; ++k) {
        sim.step();
        const auto& pairs = sim.pair_contacts();
        ASSERT_EQ(pairs.friction_total.size(), pairs.size());
        const double distance = norm(sim.particles().position[1] - sim.particles().position[0]);
        if (distance < 2 * r) {
            touched = true;
            ASSERT_EQ(pairs.size(), 1u);
            const double ledger = sim.ledger().E_friction;
            worst = std::max(worst, std::abs(pairs.friction_total[0] - ledger));
        } else if (touched) {
            separated = true;
            // The contact opened this step: its residual spring energy went to the ledger
            // and the record was cleared with the spring.
            for (double f : pairs.friction_total) EXPECT_EQ(f, 0.0);
        }
    }
    ASSERT_TRUE(touched && separated);
    const double dissipated = sim.ledger().E_friction;
    ASSERT_GT(dissipated, 0.0);
    EXPECT_LE(worst, 1e-12 * dissipated);
}

}  // namespace
}  // namespace grainlab
