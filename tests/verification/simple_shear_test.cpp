// The periodic cell under shear (velocity gradient with upper entries, docs/theory/
// boundaries.md): the Love-Weber shear stress of a sheared simple-cubic lattice against the
// contact law, reversibility of an elastic packing sheared forward and back, the ledger and
// the work split through simple shear past a tilt flip, and the flip itself.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/engine/simulation.hpp"
#include "support/lattice_packing.hpp"
#include "support/lattice_simulation.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using boundary::AxisControl;
using contact::LawKind;

contact::Material sand(double friction) {
    return testing::grain({.shear_modulus = 1e9,
                           .friction = friction,
                           .normal_stiffness = 5e5,
                           .shear_stiffness = 4e5});
}

boundary::CellLoading simple_shear(double rate) {
    boundary::CellLoading c;
    c.shear_rate = {rate, 0.0, 0.0};
    return c;
}

// Test 2 of the task: a simple-cubic lattice (spacing d = 2r - delta, linear law, no friction
// limit reached, no damping) sheared affinely by gamma in one step, before any particle can
// respond. The contacts along y have branch l = d (gamma, 1, 0), normal n = l / |l|; their
// tangential spring has taken -k_t times the tangential part of the affine displacement
// gamma d x, so the force on the upper sphere is
//   f = f_n n - k_t gamma d / (1 + gamma^2) (1, -gamma, 0),   f_n = k_n (2r - |l|),
// the contacts along x and z are untouched, and with one y contact per sphere
//   sigma_xy = (N / V) f_x l_y,   sigma_yx = (N / V) f_y l_x
// (compression positive; to first order sigma_xy = gamma (f_n - k_t d) / d^2). The spring
// takes the mean of the step's two frames (contact/start_frame.hpp): the displacement
// gamma d x lies in the old contact plane, whose normal the spring reconstructs to first
// order in the step, so the spring force differs from the new-frame closed form at order
// gamma^2 relative (5e-9 of the stress measured; the tolerance is gamma^2 = 1e-8).
TEST(SimpleShear, LatticeShearStressMatchesTheContactLaw) {
    const double r = 1e-3, d = 2.0 * r * (1.0 - 1e-4), gamma = 1e-4;
    const int side = 6;
    ParticleStore p;
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i)
                p.add_sphere({(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d}, r, 2650.0, 0);
    contact::Material m = sand(10.0);  // a Coulomb limit far away
    const std::vector<contact::Material> materials{m};
    engine::SimulationSettings s;
    s.time_step = 1e-7;
    boundary::PeriodicBox box{{0, 0, 0}, {side * d, side * d, side * d}, {true, true, true}};
    engine::Simulation sim(p, materials, LawKind::linear, s, box);
    sim.set_cell_loading(simple_shear(gamma / s.time_step));
    sim.step(true);
    ASSERT_NEAR(sim.box()->tilt.x, gamma * side * d, 1e-15);

    const double k_n = 0.5 * m.normal_stiffness, k_t = 0.5 * m.shear_stiffness;  // in series
    const double stretch = std::sqrt(1.0 + gamma * gamma);
    const double f_n = k_n * (2.0 * r - d * stretch);
    const double f_x = f_n * gamma / stretch - k_t * gamma * d / (1.0 + gamma * gamma);
    const double f_y = f_n / stretch + k_t * gamma * gamma * d / (1.0 + gamma * gamma);
    const double per_volume = 1.0 / (d * d * d);  // N / V
    const double sigma_xy = per_volume * f_x * d, sigma_yx = per_volume * f_y * gamma * d;
    const auto& stress = sim.observation().stress;
    EXPECT_NEAR(stress[1], sigma_xy, gamma * gamma * std::abs(sigma_xy));
    EXPECT_NEAR(stress[3], sigma_yx, gamma * gamma * std::abs(sigma_yx));
    EXPECT_NEAR(sim.strain().shear.x, gamma, 1e-18);
}

// A jammed packing settled to rest (solid fraction 0.66).
engine::Simulation settled_packing(LawKind law, double friction, double local_damping) {
    auto sim = testing::periodic_lattice_simulation(1.86, 0.05, sand(friction), law, local_damping);
    for (int k = 0; k < 20000; ++k) sim.step();
    return sim;
}

// Test 3: frictionless, undamped, elastic: sheared forward and back to the initial cell, the
// cell work returns to the change of stored plus kinetic energy within 1e-6 of its peak.
TEST(SimpleShear, ElasticShearForwardAndBackIsReversible) {
    auto sim = settled_packing(LawKind::hertz_mindlin, 0.0, 0.7);
    sim.set_damping({});
    sim.reset_ledger();
    const double rate = 1.0;
    sim.set_cell_loading(simple_shear(rate));
    double peak = 0.0;
    for (int k = 0; k < 4000; ++k) {
        sim.step();
        peak = std::max(peak, std::abs(sim.ledger().W_boundary));
    }
    sim.set_cell_loading(simple_shear(-rate));
    for (int k = 0; k < 4000; ++k) sim.step();
    const auto& l = sim.ledger();
    EXPECT_NEAR(sim.strain().shear.x, 0.0, 1e-12);
    EXPECT_NEAR(sim.box()->tilt.x, 0.0, 1e-15);
    EXPECT_GT(peak, 3e-3 * l.initial_energy);  // a real shear (0.2% strain of a stiff packing)
    EXPECT_NEAR(l.W_boundary, l.stored() + l.kinetic() - l.initial_energy, 1e-6 * peak);
    EXPECT_NEAR(l.W_boundary, sim.work_split().W_volumetric + sim.work_split().W_distortional,
                1e-12 * peak);
}

// Test 4: friction and local damping, the stress servo holding 100 kPa on every axis while
// xy shears at a constant rate past gamma = 0.5, where the tilt flips: the ledger closes and
// W_distortional + W_volumetric = W_boundary; no jump in stress at the flip. Measured: the
// largest |energy_error| over the run is 7.9e-7, 1.16e-6 and 1.32e-6 of the final W_boundary
// (friction takes 95% of it) in three round-off realizations (the rounding of the rebuild
// check's reference positions moves the rebuild steps, and so the order of the sums); it
// grows with the shear, not with the time step (8.8e-7 with half of it), hence 2e-6 here.
// The change of sigma_xy in the flip step is 2 Pa against up to 400 Pa in other steps.
TEST(SimpleShear, LedgerClosesThroughATiltFlip) {
    auto sim = settled_packing(LawKind::hertz_mindlin, 0.3, 0.3);
    boundary::CellLoading servo;
    for (auto& a : servo.axes) a = {AxisControl::stress, 0.0, 1e5};
    servo.max_strain_rate = 20.0;
    sim.set_cell_loading(servo);
    for (int k = 0; k < 20000; ++k) sim.step();
    sim.reset_ledger();
    const double target_gamma = 0.6;
    const double steps = 60000;
    servo.shear_rate = {target_gamma / (steps * sim.settings().time_step), 0.0, 0.0};
    sim.set_cell_loading(servo);
    double worst = 0.0, largest_jump = 0.0, flip_jump = -1.0;
    double previous_sxy = 0.0;
    for (int k = 0; k < steps; ++k) {
        const double tilt_before = sim.box()->tilt.x;
        sim.step(true);
        const auto& l = sim.ledger();
        worst = std::max(worst, std::abs(l.error()));
        const double sxy = sim.observation().stress[1];
        const double jump = std::abs(sxy - previous_sxy);
        if (k > 0) {
            if (sim.box()->tilt.x < tilt_before)
                flip_jump = jump;
            else
                largest_jump = std::max(largest_jump, jump);
        }
        previous_sxy = sxy;
    }
    const auto& l = sim.ledger();
    const auto& w = sim.work_split();
    EXPECT_NEAR(sim.strain().shear.x, target_gamma, 1e-9);
    EXPECT_LT(std::abs(sim.box()->tilt.x), 0.5 * sim.box()->length.x);  // it flipped
    ASSERT_GE(flip_jump, 0.0);
    EXPECT_LE(flip_jump, largest_jump);  // the flip step is an ordinary step
    EXPECT_GT(l.E_friction, 0.01 * l.W_boundary);
    EXPECT_LT(worst, 2e-6 * l.W_boundary);
    EXPECT_NEAR(w.W_volumetric + w.W_distortional, l.W_boundary, 1e-9 * std::abs(l.W_boundary));
    EXPECT_GT(w.W_distortional, 0.5 * l.W_boundary);  // shear work is distortional
}

// The flip's premise: a cell with tilt xy = 0.6 lx and its reduced form, xy = -0.4 lx, are
// the same lattice, so the same particles feel the same forces and store the same energy.
TEST(SimpleShear, ReducedTiltGivesTheSameForces) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 8;
    spec.spacing_ratio = 1.86;
    spec.jitter_ratio = 0.2;
    auto sample = testing::lattice_sample(spec);
    const double lx = sample.box.length.x;
    // Shear the lattice affinely to gamma = 0.6 so that it fits the tilted cell.
    for (Vec3& x : sample.particles.position) x.x += 0.6 * x.y * lx / sample.box.length.y;
    const std::vector<contact::Material> materials{sand(0.3)};
    engine::SimulationSettings s;
    s.time_step = 1e-7;
    auto build = [&](double tilt) {
        boundary::PeriodicBox box = sample.box;
        box.tilt.x = tilt;
        return engine::Simulation(sample.particles, materials, LawKind::hertz_mindlin, s, box);
    };
    const auto wide = build(0.6 * lx), reduced = build(-0.4 * lx);
    ASSERT_GT(wide.observation().contacts, 1000u);
    EXPECT_EQ(wide.observation().contacts, reduced.observation().contacts);
    const double energy = wide.ledger().E_strain_n;
    EXPECT_NEAR(reduced.ledger().E_strain_n, energy, 1e-12 * energy);
    for (int k = 0; k < 9; ++k)
        EXPECT_NEAR(reduced.observation().stress[k], wide.observation().stress[k],
                    1e-9 * wide.observation().stress[0]);
    // Forces by particle id (the storage orders differ).
    std::vector<Vec3> force(wide.particles().size());
    for (std::size_t i = 0; i < force.size(); ++i)
        force[wide.particles().id[i]] = wide.particles().force[i];
    double worst = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < force.size(); ++i) {
        const auto id = reduced.particles().id[i];
        worst = std::max(worst, norm(reduced.particles().force[i] - force[id]));
        largest = std::max(largest, norm(force[id]));
    }
    EXPECT_LT(worst, 1e-9 * largest);
}

}  // namespace
}  // namespace grainlab
