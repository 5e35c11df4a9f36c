// Issue test 3: linear law with viscous damping set from a coefficient of restitution; the
// measured rebound speed over impact speed must be within 1% of the set value. The dashpot
// work is booked in E_damp_contact and the ledger closes: to 1e-6 for the Hertzian dashpot,
// whose force grows from zero, and to 1e-4 for the linear one, whose force jumps to c v at
// first touch (a first-order error of the explicit step at that instant).
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"

namespace grainlab {
namespace {

double measured_restitution(contact::LawKind law, double restitution, bool against_wall,
                            double* balance_rel) {
    contact::Material m;
    m.normal_stiffness = 2e5;
    m.shear_stiffness = 2e5;
    m.friction = 0.0;
    m.restitution = restitution;
    const double r = 1e-3, v = 0.2;
    ParticleStore p;
    std::vector<boundary::PlaneWall> walls;
    p.add_sphere({0, 0, 0}, r, 2650, 0, {v, 0, 0});
    if (against_wall)
        walls.push_back({"target", {r + 1e-6, 0, 0}, {-1, 0, 0}, {}, 0, {}});
    else
        p.add_sphere({2 * r + 1e-6, 0, 0}, r, 2650, 0, {});
    const std::vector<contact::Material> materials{m};
    engine::SimulationSettings s;
    s.time_step = 0.01 * engine::estimate_time_step(law, materials, p).stable;
    engine::Simulation sim(p, materials, law, s, std::nullopt, walls);
    for (int k = 0; k < 20000; ++k) sim.step();
    const auto& q = sim.particles();
    const Vec3 before{against_wall ? v : v, 0, 0};
    const double after = against_wall ? -q.velocity[0].x : q.velocity[1].x - q.velocity[0].x;
    const auto& l = sim.ledger();
    *balance_rel = std::abs(l.error()) / l.largest_term();
    EXPECT_GT(l.E_damp_contact, 0.0);
    EXPECT_EQ(sim.pair_contacts().size() == 0 ? 0.0 : l.E_strain_n, 0.0);  // separated
    return after / before.x;
}

TEST(Restitution, LinearDashpotBetweenParticles) {
    for (double e : {0.9, 0.5, 0.2}) {
        double balance = 0.0;
        const double measured = measured_restitution(contact::LawKind::linear, e, false, &balance);
        EXPECT_NEAR(measured / e, 1.0, 0.01) << "set " << e << " measured " << measured;
        EXPECT_LT(balance, 1e-4);
    }
}

TEST(Restitution, LinearDashpotAgainstWall) {
    for (double e : {0.9, 0.5}) {
        double balance = 0.0;
        const double measured = measured_restitution(contact::LawKind::linear, e, true, &balance);
        EXPECT_NEAR(measured / e, 1.0, 0.01) << "set " << e << " measured " << measured;
        EXPECT_LT(balance, 1e-4);
    }
}

TEST(Restitution, HertzDashpotBetweenParticles) {
    for (double e : {0.9, 0.5, 0.2}) {
        double balance = 0.0;
        const double measured =
            measured_restitution(contact::LawKind::hertz_mindlin, e, false, &balance);
        EXPECT_NEAR(measured / e, 1.0, 0.01) << "set " << e << " measured " << measured;
        EXPECT_LT(balance, 1e-6);
    }
}

}  // namespace
}  // namespace grainlab
