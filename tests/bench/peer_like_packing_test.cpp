// The benchmark's prepared packing (bench/graded_assembly.hpp, peer_like_packing) is of the
// peers' kind: 1,000 spheres of radius 0.9-1.1 mm in a periodic cell at solid fraction
// 0.64 +- 0.01, Z within 5.5-6.5 and a mean pressure of the order of 1 MPa, with the
// reference's material and time step; a gas too dense to hold the spheres is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "dense_packing.hpp"
#include "graded_assembly.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::bench {
namespace {

// The peers' material and run settings (../shared/bench/peers/packings/dense_10000.json);
// two spheres give the radius range.
DensePacking peer_reference() {
    DensePacking p;
    p.position = {{0.001, 0.001, 0.001}, {0.004, 0.004, 0.004}};
    p.radius = {0.9e-3, 1.1e-3};
    p.box.length = {0.01, 0.01, 0.01};
    p.box.periodic = {true, true, true};
    p.material.shear_modulus = 29e9;
    p.material.poisson_ratio = 0.2;
    p.material.density = 2650.0;
    p.material.friction = 0.25;
    p.material.restitution = 0.5;
    p.time_step = 2e-7;
    p.skin = 2e-4;
    p.untimed_steps = 200;
    p.timed_steps = 2000;
    return p;
}

TEST(PeerLikePacking, ThousandSpheresAreDenseLoadedAndOfThePeersKind) {
    const DensePacking reference = peer_reference();
    const DensePacking p = peer_like_packing(1000, reference, 1);
    ASSERT_EQ(p.size(), 1000u);
    const auto [r_min, r_max] = std::minmax_element(p.radius.begin(), p.radius.end());
    EXPECT_GE(*r_min, 0.9e-3);
    EXPECT_LE(*r_max, 1.1e-3);
    EXPECT_EQ(p.time_step, reference.time_step);
    EXPECT_EQ(p.skin, reference.skin);
    EXPECT_EQ(p.material.friction, reference.material.friction);

    double solid = 0.0;
    for (double r : p.radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const Vec3 l = p.box.length;
    EXPECT_NEAR(solid / (l.x * l.y * l.z), 0.64, 0.01);

    engine::SimulationSettings settings;
    settings.time_step = p.time_step;
    settings.skin = p.skin;
    engine::Simulation sim(make_particles(p), {p.material}, contact::LawKind::hertz_mindlin,
                           settings, p.box);
    sim.step(true);
    const engine::Observation& obs = sim.observation();
    EXPECT_GE(obs.coordination, 5.5);
    EXPECT_LE(obs.coordination, 6.5);
    ASSERT_TRUE(obs.has_stress);
    const double pressure = (obs.stress[0] + obs.stress[4] + obs.stress[8]) / 3.0;
    EXPECT_GT(pressure, 0.5e6);
    EXPECT_LT(pressure, 2e6);
}

TEST(PeerLikePacking, RefusesAnEmptyReference) {
    EXPECT_THROW(peer_like_packing(1000, DensePacking{}, 1), InputError);
}

}  // namespace
}  // namespace grainlab::bench
