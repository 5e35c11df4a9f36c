// Issue test 5: the energy ledger closes.
//
// The ledger books, in the force loop and the integrator's kicks, exactly the work each
// force does in the discrete scheme; what remains in energy_error is the truncation error
// of velocity Verlet on the elastic contact forces: second order in the time step, and
// proportional to the energy moved by fast (dynamic) motion. So:
//  - a dense frictional packing relaxing under local damping from near equilibrium (the
//    situation of every quasi-static lab stage) and a frictionless elastic gas in a
//    periodic box keep |energy_error| below 1e-6 of the largest ledger term;
//  - a violent relaxation (a packing released from large overlaps) shows an error that
//    falls as dt^2: halving the step divides it by 4 (within 25%), so no term is booked
//    to first order only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/boundary/cylinder_wall.hpp"
#include "grainlab/engine/simulation.hpp"
#include "support/law_param.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/lattice_packing.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using contact::LawKind;
using contact::Material;

Material sand(double friction) { return testing::grain({.friction = friction}); }

double worst_balance(engine::Simulation& sim, int steps) {
    double worst = 0.0;
    for (int s = 0; s < steps; ++s) {
        sim.step();
        const auto& l = sim.ledger();
        worst = std::max(worst, std::abs(l.error()) / l.largest_term());
    }
    return worst;
}

// A dense 1000-sphere packing released from overlaps of a few per cent of the radius.
testing::LatticeSample overlapping_packing() {
    testing::LatticeSpec spec;
    spec.cells_per_side = 10;
    spec.spacing_ratio = 1.97;
    spec.jitter_ratio = 0.02;
    return testing::lattice_sample(spec);
}

double violent_relaxation_error(LawKind law, double step_fraction) {
    const auto sample = overlapping_packing();
    const std::vector<Material> materials{sand(0.3)};
    engine::SimulationSettings s;
    s.time_step = step_fraction * engine::estimate_time_step(law, materials, sample.particles).stable;
    s.damping.local_coefficient = 0.3;
    engine::Simulation sim(sample.particles, materials, law, s, sample.box);
    const int steps = static_cast<int>(300 * 0.2 / step_fraction);
    worst_balance(sim, steps);
    return std::abs(sim.ledger().error()) / sim.ledger().largest_term();
}

// A dense frictional lattice packing (solid fraction 0.66, above random close packing: it
// jams with a prestress) settled under local damping 0.7 for `steps` steps.
std::unique_ptr<engine::Simulation> settled_dense_packing(LawKind law, int cells_per_side,
                                                          int steps,
                                                          contact::TangentialForm form,
                                                          double step_fraction = 0.2) {
    testing::LatticeSpec spec;
    spec.cells_per_side = cells_per_side;
    spec.spacing_ratio = 1.86;
    spec.jitter_ratio = 0.05;
    const auto sample = testing::lattice_sample(spec);
    const std::vector<Material> materials{sand(0.3)};
    engine::SimulationSettings s;
    s.time_step =
        step_fraction * engine::estimate_time_step(law, materials, sample.particles).stable;
    s.damping.local_coefficient = 0.7;
    s.tangential_form = form;
    auto sim = std::make_unique<engine::Simulation>(sample.particles, materials, law, s,
                                                    sample.box);
    for (int k = 0; k < steps; ++k) sim->step();
    return sim;
}

class EnergyBalance : public ::testing::TestWithParam<LawKind> {};

TEST_P(EnergyBalance, DensePackingRelaxingUnderLocalDamping) {
    const auto settled =
        settled_dense_packing(GetParam(), 10, 6000, contact::TangentialForm::incremental);
    engine::Simulation& sim = *settled;
    // A small isotropic strain increment (1e-5), then relaxation with the ledger checked.
    for (auto& x : sim.particles().position) x *= 1.0 - 1e-5;
    sim.reset_ledger();
    const double kinetic_before = sim.ledger().kinetic();
    const double worst = worst_balance(sim, 2000);
    const auto& l = sim.ledger();
    EXPECT_GT(l.E_damp_local, 0.0);           // it really relaxed...
    EXPECT_GT(l.E_friction, 0.0);             // ...with sliding contacts
    EXPECT_GT(l.E_damp_local + l.E_friction, kinetic_before);
    EXPECT_LT(worst, 1e-6) << "final error " << l.error() << " J of " << l.largest_term() << " J";
}

TEST_P(EnergyBalance, ElasticGasInPeriodicBox) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 8;
    spec.spacing_ratio = 4.0;  // solid fraction about 0.065
    spec.jitter_ratio = 0.5;
    spec.speed = 0.5;
    const auto sample = testing::lattice_sample(spec);
    const std::vector<Material> materials{sand(0.0)};
    engine::SimulationSettings s;
    s.time_step =
        0.02 * engine::estimate_time_step(GetParam(), materials, sample.particles).stable;
    engine::Simulation sim(sample.particles, materials, GetParam(), s, sample.box);
    const double worst = worst_balance(sim, 15000);
    const auto& l = sim.ledger();
    EXPECT_GT(sim.neighbor_builds(), 2u);  // particles really travelled
    EXPECT_EQ(l.E_friction, 0.0);
    EXPECT_NEAR(l.kinetic() + l.stored(), l.initial_energy, 1e-6 * l.initial_energy);
    EXPECT_LT(worst, 1e-6) << "final error " << l.error() << " J of " << l.largest_term() << " J";
}

TEST_P(EnergyBalance, ViolentRelaxationErrorIsSecondOrderInTheStep) {
    const double coarse = violent_relaxation_error(GetParam(), 0.1);
    const double fine = violent_relaxation_error(GetParam(), 0.05);
    EXPECT_NEAR(coarse / fine, 4.0, 1.0) << coarse << " vs " << fine;
    EXPECT_LT(coarse, 3e-3);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, EnergyBalance, testing::both_laws, testing::LawName());

// A jammed frictional packing (216 spheres, settled briefly under local damping 0.7) left to
// move without damping: its contacts roll and turn while the stored energy flows into motion
// and friction. The spring's displacement in its two frames (contact/start_frame.hpp) keeps
// the error of second order: measured 2.0e-10 J, 3.9e-11 J, 1.1e-11 J at 0.2, 0.1, 0.05 of
// the step estimate, where the new frame alone gave 1.85e-7, 8.9e-8 and 4.7e-8 J (first
// order). The test asks for a ratio above 3 between 0.2 and 0.1 (first order gives 2) and an
// error below 1e-8 of the largest ledger term.
double rolling_relaxation_error(double step_fraction) {
    const int settle = static_cast<int>(800 / step_fraction), steps = settle * 3 / 4;
    const auto settled = settled_dense_packing(LawKind::hertz_mindlin, 6, settle,
                                               contact::TangentialForm::incremental, step_fraction);
    engine::Simulation& sim = *settled;
    sim.set_damping({});
    sim.reset_ledger();
    for (int k = 0; k < steps; ++k) sim.step();
    EXPECT_GT(sim.ledger().E_friction, 0.0);
    EXPECT_GT(sim.ledger().kinetic(), 1e-4);  // it really moved: 4.7e-3 J of 8.4e1 J stored
    return std::abs(sim.ledger().error()) / sim.ledger().largest_term();
}

TEST(EnergyBalanceRolling, FrictionalRelaxationErrorIsSecondOrderInTheStep) {
    const double coarse = rolling_relaxation_error(0.2), fine = rolling_relaxation_error(0.1);
    EXPECT_GT(coarse / fine, 3.0) << coarse << " vs " << fine;
    EXPECT_LT(coarse, 1e-8);
}

// A sphere launched around the inside of a cylinder wall (no gravity): it slides, then
// rolls, pressed on the wall by its own motion, so the contact normal turns with it. With the
// wall's curvature in the spring's two frames (boundary/wall_motion.hpp) the error after
// 200,000 steps is 5.4e-7 of the initial energy (1.2e-6 before the spring's share of the
// drift in which a contact opens was booked, engine/wall_set.hpp); with the new frame alone
// it was 1.35e-5, falling as the step (6.3e-6, 2.6e-6 at half and a quarter of it).
TEST(EnergyBalanceRolling, SphereCirclingInACylinderWall) {
    ParticleStore p;
    const double r = 1e-3, radius = 5e-3;
    p.add_sphere({radius - 0.999 * r, 0, 0}, r, 2650.0, 0, {0, 0.5, 0.05}, {0, 0, 30.0});
    const std::vector<Material> materials{testing::grain({.shear_modulus = 1e8, .friction = 0.3})};
    boundary::CylinderWall cylinder;
    cylinder.radius = radius;
    engine::SimulationSettings s;
    s.time_step =
        0.2 * engine::estimate_time_step(LawKind::hertz_mindlin, materials, p).stable;
    engine::Simulation sim(p, materials, LawKind::hertz_mindlin, s, std::nullopt, {}, {cylinder});
    for (int k = 0; k < 200000; ++k) sim.step();
    const auto& l = sim.ledger();
    EXPECT_GT(l.E_friction, 0.3 * l.initial_energy);  // it slid (4.6e-7 of 1.4e-6 J)...
    EXPECT_GT(l.kinetic(), 0.5 * l.initial_energy);   // ...then rolled on
    std::printf("[ circling ] error %.3g of the initial energy\n", l.error() / l.initial_energy);
    EXPECT_LT(std::abs(l.error()), 3e-6 * l.initial_energy) << l.error() << " J";
}

// An FCC lattice (108 spheres, 1 % overlaps) compressed along z by the cell, affinely (by
// symmetry no sphere leaves its lattice site), with friction high enough that every spring
// sticks: the only error left is round-off. Referring the step's affine displacement to the
// branch at the step's end without the factor M^-1 (velocity_gradient.hpp) left 2.4e-8 of the
// boundary work, first order in the step; measured now below 1e-9.
TEST(EnergyBalanceRolling, AffineCompressionOfAStickingLatticeClosesToRoundOff) {
    const double r = 1e-3, a = 2.0 * std::sqrt(2.0) * r * (1.0 - 1e-2);
    const int cells = 3;
    ParticleStore p;
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j)
            for (int k = 0; k < cells; ++k)
                for (const auto& b : basis)
                    p.add_sphere({(i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a}, r, 2650.0, 0);
    const double side = cells * a;
    const boundary::PeriodicBox box{{-0.25 * a, -0.25 * a, -0.25 * a}, {side, side, side},
                                    {true, true, true}};
    const std::vector<Material> materials{testing::grain({.shear_modulus = 1e9, .friction = 0.3})};
    engine::SimulationSettings s;
    s.time_step =
        0.2 * engine::estimate_time_step(LawKind::hertz_mindlin, materials, p).stable;
    engine::Simulation sim(p, materials, LawKind::hertz_mindlin, s, box);
    const int steps = 20000;
    boundary::CellLoading load;
    load.axes[2].mode = boundary::AxisControl::strain_rate;
    load.axes[2].strain_rate = 1e-3 / (steps * s.time_step);  // 0.1 % over the run
    load.max_strain_rate = 1e9;
    sim.set_cell_loading(load);
    for (int k = 0; k < steps; ++k) sim.step();
    const auto& l = sim.ledger();
    EXPECT_GT(l.E_strain_t, 1e-5);  // the springs took 4.7e-5 J
    EXPECT_EQ(l.E_friction, 0.0);   // and none slid
    EXPECT_LT(std::abs(l.error()), 1e-9 * l.W_boundary) << l.error() << " J of " << l.W_boundary;
}

// Both tangential forms of the Hertz-Mindlin law on a settled, prestressed frictional packing
// sheared by the periodic cell (simple shear to 1 %, then back by half, so contacts load,
// slide and unload): the ledger closes to 1e-6 of its largest term; the total form books a
// W_tangential_stiffness, the incremental one none.
class TangentialFormBalance : public ::testing::TestWithParam<contact::TangentialForm> {};

TEST_P(TangentialFormBalance, ShearedPackingClosesTheLedger) {
    const auto settled = settled_dense_packing(LawKind::hertz_mindlin, 8, 4000, GetParam());
    engine::Simulation& sim = *settled;
    sim.set_damping({.local_coefficient = 0.1});
    sim.reset_ledger();
    boundary::CellLoading shear;
    const int steps = 3000;
    shear.shear_rate = {0.01 / (steps * sim.settings().time_step), 0.0, 0.0};
    sim.set_cell_loading(shear);
    double worst = worst_balance(sim, steps);
    shear.shear_rate = -shear.shear_rate;
    sim.set_cell_loading(shear);
    worst = std::max(worst, worst_balance(sim, steps / 2));
    const auto& l = sim.ledger();
    EXPECT_GT(l.W_boundary, 0.0);
    EXPECT_GT(l.E_friction, 0.0);
    EXPECT_LT(worst, 1e-6) << "final error " << l.error() << " J of " << l.largest_term() << " J";
    if (GetParam() == contact::TangentialForm::total)
        EXPECT_NE(l.W_tangential_stiffness, 0.0);
    else
        EXPECT_EQ(l.W_tangential_stiffness, 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothForms, TangentialFormBalance,
                         ::testing::Values(contact::TangentialForm::incremental,
                                           contact::TangentialForm::total),
                         [](const ::testing::TestParamInfo<contact::TangentialForm>& info) {
                             return info.param == contact::TangentialForm::total
                                        ? std::string("total")
                                        : std::string("incremental");
                         });

}  // namespace
}  // namespace grainlab
