// The engine's results do not depend on the number of threads: forces, torques, positions,
// velocities and every ledger term come out bit for bit the same with 1, 2, 3 and 5 threads, on
// a sample large enough that the pair loop runs in several chunks and the particle sums in
// several fixed chunks (neighbor/pair_chunks.hpp, engine/fixed_chunk_sum.hpp).
#include <gtest/gtest.h>

#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/threads.hpp"
#include "support/lattice_packing.hpp"
#include "support/particle_comparison.hpp"
#include "support/test_materials.hpp"

namespace grainlab::engine {
namespace {

struct Outcome {
    ParticleStore particles;
    energy::EnergyLedger ledger;
    std::size_t chunks = 0;
    Observation observation;
};

// A dense, moving lattice (16^3 = 4096 spheres) with contact dashpots and local damping,
// stepped with a stress-servo cell (affine velocities, stress sums) and observed steps.
Outcome run_with_threads(int threads) {
    set_thread_count(threads);
    testing::LatticeSpec spec;
    spec.cells_per_side = 16;
    spec.spacing_ratio = 1.97;
    spec.jitter_ratio = 0.05;
    spec.speed = 0.5;
    testing::LatticeSample sample = testing::lattice_sample(spec);
    testing::GrainSpec grain;
    grain.shear_modulus = 1e9;
    contact::Material material = testing::grain(grain);
    material.restitution = 0.6;
    SimulationSettings settings;
    settings.time_step = 2e-7;
    settings.damping.local_coefficient = 0.1;
    Simulation sim(std::move(sample.particles), {material}, contact::LawKind::hertz_mindlin,
                   settings, sample.box);
    boundary::CellLoading loading;
    for (auto& axis : loading.axes) {
        axis.mode = boundary::AxisControl::stress;
        axis.target_stress = 1e5;
    }
    loading.max_strain_rate = 50.0;
    sim.set_cell_loading(loading);
    for (int s = 0; s < 150; ++s) sim.step(s % 50 == 0);
    Outcome out{sim.particles(), sim.ledger(), sim.pair_contacts().chunks.count(),
                sim.observation()};
    set_thread_count(1);
    return out;
}

void expect_identical(const Outcome& a, const Outcome& b) {
    grainlab::testing::expect_identical_particles(a.particles, b.particles);
    const energy::EnergyLedger& la = a.ledger;
    const energy::EnergyLedger& lb = b.ledger;
    EXPECT_EQ(la.W_boundary, lb.W_boundary);
    EXPECT_EQ(la.W_gravity, lb.W_gravity);
    EXPECT_EQ(la.E_kin_t, lb.E_kin_t);
    EXPECT_EQ(la.E_kin_r, lb.E_kin_r);
    EXPECT_EQ(la.E_strain_n, lb.E_strain_n);
    EXPECT_EQ(la.E_strain_t, lb.E_strain_t);
    EXPECT_EQ(la.E_friction, lb.E_friction);
    EXPECT_EQ(la.E_damp_local, lb.E_damp_local);
    EXPECT_EQ(la.E_damp_viscous, lb.E_damp_viscous);
    EXPECT_EQ(la.E_damp_contact, lb.E_damp_contact);
    EXPECT_EQ(la.error(), lb.error());
    EXPECT_EQ(a.observation.contacts, b.observation.contacts);
    EXPECT_EQ(a.observation.sliding_fraction, b.observation.sliding_fraction);
    EXPECT_EQ(a.observation.stress, b.observation.stress);
}

TEST(ThreadCount, ForcesStateAndLedgerAreBitIdenticalFor1To5Threads) {
    const Outcome one = run_with_threads(1);
    // The sample must exercise the parallel paths: several pair chunks, contacts, energy.
    EXPECT_GE(one.chunks, 6u);
    EXPECT_GT(one.observation.contacts, 1000u);
    EXPECT_GT(one.ledger.E_strain_n, 0.0);
    EXPECT_GT(one.ledger.E_friction, 0.0);
    EXPECT_GT(one.ledger.E_damp_contact, 0.0);
    EXPECT_NE(one.ledger.W_boundary, 0.0);
    for (int threads : {2, 3, 5}) {  // 5: more threads than colour groups
        SCOPED_TRACE(threads);
        expect_identical(one, run_with_threads(threads));
    }
}

TEST(ThreadCount, ChoiceFollowsRequestThenEnvironmentThenOne) {
    EXPECT_EQ(choose_thread_count(3), 3);
    EXPECT_GE(choose_thread_count(std::nullopt), 1);
}

}  // namespace
}  // namespace grainlab::engine
