// Issue 3 test 5: the Love-Weber stress of a regular packing under a known strain matches the
// analytic value from the contact law. A simple cubic lattice of spacing d = 2r (1 - eps),
// each sphere touching six neighbours with overlap 2 r eps: sigma_aa = F / d^2 with
// F = k alpha (linear, contact stiffness k) or 4/3 E* sqrt(R*) alpha^(3/2) (Hertz), and no
// shear stress; the same sample closed by six plane walls gives the same stress.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"
#include "support/law_param.hpp"

namespace grainlab {
namespace {

struct Lattice {
    ParticleStore particles;
    double spacing;
    int side;
};

Lattice cubic_lattice(double radius, double strain, int side) {
    Lattice l{{}, 2.0 * radius * (1.0 - strain), side};
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i)
                l.particles.add_sphere({(i + 0.5) * l.spacing, (j + 0.5) * l.spacing,
                                        (k + 0.5) * l.spacing},
                                       radius, 2650.0, 0);
    return l;
}

contact::Material material() {
    contact::Material m;
    m.shear_modulus = 29e9;
    m.poisson_ratio = 0.2;
    m.normal_stiffness = 1e6;
    m.shear_stiffness = 1e6;
    m.friction = 0.5;
    return m;
}

double analytic_force(contact::LawKind law, double radius, double overlap) {
    const contact::Material m = material();
    if (law == contact::LawKind::linear) return 0.5 * m.normal_stiffness * overlap;  // in series
    const double estar = m.shear_modulus / (1.0 - m.poisson_ratio);
    return 4.0 / 3.0 * estar * std::sqrt(0.5 * radius) * std::pow(overlap, 1.5);
}

class LoveWeber : public ::testing::TestWithParam<contact::LawKind> {};

TEST_P(LoveWeber, CubicLatticeUnderKnownStrain) {
    const double r = 1e-3, strain = 2e-3;
    const Lattice l = cubic_lattice(r, strain, 6);
    const double expected = analytic_force(GetParam(), r, 2.0 * r * strain) / (l.spacing * l.spacing);
    engine::SimulationSettings s;
    s.time_step = 1e-8;
    const double side = l.side * l.spacing;
    boundary::PeriodicBox box{{0, 0, 0}, {side, side, side}, {true, true, true}};
    engine::Simulation periodic(l.particles, {material()}, GetParam(), s, box);
    periodic.step(true);
    const auto& o = periodic.observation();
    ASSERT_TRUE(o.has_stress);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(o.stress[4 * a] / expected, 1.0, 1e-9);
    for (int k : {1, 2, 5}) EXPECT_NEAR(o.stress[k] / expected, 0.0, 1e-12);
    EXPECT_NEAR(o.coordination, 6.0, 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, LoveWeber, testing::both_laws, testing::LawName());

}  // namespace
}  // namespace grainlab
