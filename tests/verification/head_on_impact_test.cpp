// Elastic head-on impact of two equal Hertz spheres (no damping) against Hertz theory:
// contact duration t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5), maximum overlap
// alpha_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), with v the approach speed.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"

namespace grainlab {
namespace {

using contact::LawKind;
using contact::Material;

struct ImpactResult {
    double duration = 0.0, max_overlap = 0.0, rebound_speed = 0.0, max_error_rel = 0.0;
};

// Runs the impact with time step dt_fraction x the Hertz contact time.
ImpactResult collide(double approach_speed, double dt_fraction) {
    Material m;
    m.density = 2650.0;
    m.shear_modulus = 29e9;
    m.poisson_ratio = 0.2;
    m.friction = 0.0;
    const double r = 1e-3;
    ParticleStore p;
    p.add_sphere({-r - 1e-6, 0, 0}, r, m.density, 0, {0.5 * approach_speed, 0, 0});
    p.add_sphere({r + 1e-6, 0, 0}, r, m.density, 0, {-0.5 * approach_speed, 0, 0});
    const double estar = m.young_modulus() / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double rstar = 0.5 * r, mstar = 0.5 * p.mass(0);
    const double tc = 2.87 * std::pow(mstar * mstar / (rstar * estar * estar * approach_speed), 0.2);
    engine::SimulationSettings s;
    s.time_step = tc * dt_fraction;
    engine::Simulation sim(p, {m}, LawKind::hertz_mindlin, s);
    ImpactResult out;
    bool touching = false, done = false;
    double start = 0.0;
    while (!done && sim.time() < 10 * tc) {
        sim.step();
        const auto& q = sim.particles();
        const double gap = norm(q.position[1] - q.position[0]) - 2 * r;
        if (gap < 0 && !touching) {
            touching = true;
            start = sim.time();
        }
        if (touching) out.max_overlap = std::max(out.max_overlap, -gap);
        if (touching && gap >= 0) {
            out.duration = sim.time() - start;
            done = true;
        }
        const auto& l = sim.ledger();
        out.max_error_rel = std::max(out.max_error_rel, std::abs(l.error()) / l.largest_term());
    }
    for (int k = 0; k < 20; ++k) sim.step();
    const auto& q = sim.particles();
    out.rebound_speed = norm(q.velocity[1] - q.velocity[0]);
    return out;
}

TEST(HeadOnImpact, MatchesHertzTheory) {
    const double v = 0.5;
    const ImpactResult res = collide(v, 1.0 / 400.0);
    Material m;
    const double estar = m.young_modulus() / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
    const double r = 1e-3, rstar = 0.5 * r;
    const double mass = 2650.0 * 4.0 / 3.0 * M_PI * r * r * r, mstar = 0.5 * mass;
    const double tc = 2.87 * std::pow(mstar * mstar / (rstar * estar * estar * v), 0.2);
    const double amax = std::pow(15.0 * mstar * v * v / (16.0 * estar * std::sqrt(rstar)), 0.4);
    EXPECT_NEAR(res.duration / tc, 1.0, 0.01);
    EXPECT_NEAR(res.max_overlap / amax, 1.0, 0.01);
    EXPECT_NEAR(res.rebound_speed / v, 1.0, 1e-6);
    // The ledger follows the collision: the stored energy returns to kinetic energy.
    EXPECT_LT(res.max_error_rel, 1e-4);
}

}  // namespace
}  // namespace grainlab
