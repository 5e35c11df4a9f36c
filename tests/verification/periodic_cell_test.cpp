// Issue 3 tests on the deformable periodic cell: the stress servo reaches and holds its
// target (test 3), the cell's work V sigma : d(eps) balances the stored energy of an elastic
// packing compressed and released (test 1), and the ledger closes under friction and damping
// through an isotropic compression and a strain-controlled shear (test 2).
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"
#include "support/lattice_simulation.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using boundary::AxisControl;
using contact::LawKind;

// Softer grains than quartz (G = 1 GPa) keep the tests fast; the servo and the ledger do
// not depend on the stiffness.
contact::Material sand(double friction) {
    return testing::grain({.shear_modulus = 1e9, .friction = friction, .normal_stiffness = 5e5,
                           .shear_stiffness = 4e5});
}

engine::Simulation loose_sample(LawKind law, double friction, double local_damping) {
    return testing::periodic_lattice_simulation(2.3, 0.1, sand(friction), law, local_damping);
}

boundary::CellLoading isotropic(double pressure, double max_rate) {
    boundary::CellLoading c;
    for (auto& a : c.axes) a = {AxisControl::stress, 0.0, pressure};
    c.max_strain_rate = max_rate;
    return c;
}

double stress(const engine::Simulation& sim, int axis) {
    return sim.observation().stress[4 * axis];
}

// Runs until the mean stress is within 0.5% of the target with all axes within 1%.
bool consolidate(engine::Simulation& sim, double target, long max_steps) {
    for (long k = 0; k < max_steps; ++k) {
        sim.step(k % 50 == 0);
        if (k % 50 != 0) continue;
        bool ok = true;
        for (int a = 0; a < 3; ++a) ok = ok && std::abs(stress(sim, a) / target - 1.0) < 0.005;
        if (ok && sim.ledger().kinetic() < 1e-4 * sim.ledger().stored()) return true;
    }
    return false;
}

class CellServo : public ::testing::TestWithParam<double> {};

TEST_P(CellServo, ReachesAndHoldsTargetDuringAxialCompression) {
    const double target = GetParam();
    auto sim = loose_sample(LawKind::hertz_mindlin, 0.3, 0.3);
    sim.set_cell_loading(isotropic(target, 20.0));
    ASSERT_TRUE(consolidate(sim, target, 60000));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(stress(sim, a) / target, 1.0, 0.01);
    // Drained triaxial: z at a constant strain rate, x and y held at the target.
    auto loading = isotropic(target, 20.0);
    loading.axes[2] = {AxisControl::strain_rate, 0.5, 0.0};
    sim.set_cell_loading(loading);
    const double start = sim.strain().normal.z;
    double worst = 0.0;
    while (sim.strain().normal.z - start < 0.01) {
        sim.step(true);
        for (int a = 0; a < 2; ++a) worst = std::max(worst, std::abs(stress(sim, a) / target - 1.0));
    }
    EXPECT_LT(worst, 0.01);
    EXPECT_GT(stress(sim, 2), 1.2 * target);  // the sample carries a deviator
}

// Test 1: a frictionless, undamped, elastic packing (jammed, settled to rest) compressed
// isotropically at a constant rate and released back to the initial cell: the cell work
// returns to the change of stored plus kinetic energy within 1e-6 of its peak (measured
// 5.0e-7), and W_volumetric + W_distortional = W_boundary. The lattice spacing is 1.83 radii:
// at 1.86 the packing is barely jammed, and whether it rearranges during the cycle (the
// released energy then stays as motion, 7.6e-4 of the peak) follows the round-off.
TEST(CellEnergy, ElasticCompressionAndReleaseIsReversible) {
    auto sim = testing::periodic_lattice_simulation(1.83, 0.05, sand(0.0), LawKind::hertz_mindlin, 0.7);
    for (int k = 0; k < 20000; ++k) sim.step();
    sim.set_damping({});
    sim.reset_ledger();
    boundary::CellLoading load;
    for (auto& a : load.axes) a = {AxisControl::strain_rate, 0.5, 0.0};
    sim.set_cell_loading(load);
    double peak = 0.0;
    for (int k = 0; k < 4000; ++k) {
        sim.step();
        peak = std::max(peak, std::abs(sim.ledger().W_boundary));
    }
    for (auto& a : load.axes) a.strain_rate = -0.5;
    sim.set_cell_loading(load);
    for (int k = 0; k < 4000; ++k) sim.step();
    const auto& l = sim.ledger();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(sim.strain().normal[a], 0.0, 1e-8);  // (1 - x)(1 + x) != 1
    EXPECT_GT(peak, 0.15 * l.initial_energy);  // a real compression (0.20)
    EXPECT_NEAR(l.W_boundary, l.stored() + l.kinetic() - l.initial_energy, 1e-6 * peak);
    EXPECT_LT(std::abs(l.W_boundary), 1e-3 * peak);  // and it came back
    EXPECT_NEAR(l.W_boundary, sim.work_split().W_volumetric + sim.work_split().W_distortional,
                1e-12 * peak);
}

// Test 2: with friction and local damping the ledger closes through an isotropic
// compression (p0 -> 2 p0) and a strain-controlled shear: the largest |energy_error| over
// the run stays below 1e-7 of the final boundary work (measured 1.7e-8; a spring updated in
// its new frame alone, contact/start_frame.hpp, gave 4.2e-7). The figure is taken against
// the final work, not the running one: in the first steps the servo's start moves 1e-12 J
// per step against a boundary work of 1e-6 J, a ratio that says nothing of the balance.
TEST(CellEnergy, LedgerClosesWithFrictionAndDamping) {
    auto sim = loose_sample(LawKind::hertz_mindlin, 0.3, 0.3);
    sim.set_cell_loading(isotropic(1e5, 20.0));
    ASSERT_TRUE(consolidate(sim, 1e5, 60000));
    sim.reset_ledger();
    sim.set_cell_loading(isotropic(2e5, 1.0));
    double worst = 0.0;
    auto run = [&](int steps) {
        for (int k = 0; k < steps; ++k) {
            sim.step();
            worst = std::max(worst, std::abs(sim.ledger().error()));
        }
    };
    run(5000);
    auto shear = isotropic(2e5, 1.0);
    shear.axes[2] = {AxisControl::strain_rate, 0.5, 0.0};
    sim.set_cell_loading(shear);
    run(10000);
    const auto& l = sim.ledger();
    EXPECT_GT(l.E_friction, 0.01 * l.W_boundary);
    EXPECT_LT(worst, 1e-7 * l.W_boundary) << worst << " J of " << l.W_boundary << " J";
}

INSTANTIATE_TEST_SUITE_P(Targets, CellServo, ::testing::Values(1e5, 1e6),
                         [](const auto& info) { return info.param < 5e5 ? "100kPa" : "1MPa"; });

}  // namespace
}  // namespace grainlab
