// The contact history of the listed pairs lives in pools of blocks of at most 65,535 pairs
// (neighbor/pair_chunks.hpp). Where a history lives must change no result: runs cut into
// blocks of a few pairs (many blocks in every chunk) or of one pair must give, bit for bit,
// the forces, motion, ledger and pair histories of a run with the default blocks (one per
// chunk on this sample), for any number of threads, across neighbour builds, a particle
// removal (which joins the list into one chunk) and a state saved and restored into a
// simulation with other blocks.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/threads.hpp"
#include "support/lattice_packing.hpp"
#include "support/particle_comparison.hpp"
#include "support/test_materials.hpp"

namespace grainlab::engine {
namespace {

struct PairHistory {
    ParticleId first, second;
    contact::ContactHistory history;
    bool operator==(const PairHistory& o) const {
        return first == o.first && second == o.second &&
               history.tangential_force == o.history.tangential_force &&
               history.tangential_strain_energy == o.history.tangential_strain_energy;
    }
};

struct Outcome {
    ParticleStore particles;
    std::vector<double> ledger;
    std::vector<PairHistory> histories;  // in list order
    std::size_t builds = 0;
    std::size_t chunks = 0, blocks = 0;  // at the step before the removal
};

SimulationSettings settings_with(std::uint32_t block_pairs) {
    SimulationSettings settings;
    settings.time_step = 2e-7;
    settings.skin = 4e-5;  // small, for a build every few tens of steps
    settings.damping.local_coefficient = 0.1;
    settings.history_block_pairs = block_pairs;
    return settings;
}

// A dense, moving lattice (16^3 = 4096 spheres) with contact dashpots, stepped 200 times; 41
// particles are removed after step 70. With `restore_into`, the state saved after step 120
// continues in a new simulation whose blocks are that long.
Outcome run(std::uint32_t block_pairs, int threads, std::uint32_t restore_into = 0) {
    set_thread_count(threads);
    testing::LatticeSpec spec;
    spec.cells_per_side = 16;
    spec.spacing_ratio = 1.97;
    spec.jitter_ratio = 0.05;
    spec.speed = 2.0;
    testing::LatticeSample sample = testing::lattice_sample(spec);
    testing::GrainSpec grain;
    grain.shear_modulus = 1e9;
    contact::Material material = testing::grain(grain);
    material.restitution = 0.6;
    auto sim = std::make_unique<Simulation>(sample.particles, std::vector{material},
                                            contact::LawKind::hertz_mindlin,
                                            settings_with(block_pairs), sample.box);
    Outcome out;
    for (int s = 0; s < 200; ++s) {
        if (s == 70) {
            out.chunks = sim->pair_contacts().chunks.count();
            out.blocks = sim->pair_contacts().chunks.blocks();
            std::vector<ParticleId> ids;
            for (ParticleId id = 5; id < 4096; id += 100) ids.push_back(id);
            sim->remove_particles(ids);
        }
        if (s == 120 && restore_into) {
            std::stringstream saved;
            sim->save_state(saved);
            const std::string bytes = saved.str();
            std::istringstream for_particles(bytes), for_state(bytes);
            auto restored = std::make_unique<Simulation>(
                Simulation::particles_of_state(for_particles, "saved", std::vector{material}),
                std::vector{material}, contact::LawKind::hertz_mindlin, settings_with(restore_into),
                sample.box);
            restored->restore_state(for_state, "saved");
            std::stringstream again;
            restored->save_state(again);
            EXPECT_EQ(again.str(), bytes);  // the restored state is the saved one
            sim = std::move(restored);
        }
        sim->step(s % 50 == 0);
    }
    out.particles = sim->particles();
    const auto values = sim->ledger().values();
    out.ledger.assign(values.begin(), values.end());
    out.builds = sim->neighbor_builds();
    const ParticleStore& p = sim->particles();
    const neighbor::PairContacts& pairs = sim->pair_contacts();
    pairs.for_each_pair([&](std::uint32_t i, std::size_t k, const contact::ContactHistory& h) {
        out.histories.push_back({p.id[i], p.id[pairs.second(k)], h});
    });
    set_thread_count(1);
    return out;
}

void expect_identical(const Outcome& a, const Outcome& b) {
    grainlab::testing::expect_identical_particles(a.particles, b.particles);
    EXPECT_EQ(a.ledger, b.ledger);
    EXPECT_EQ(a.builds, b.builds);
    EXPECT_TRUE(a.histories == b.histories);
}

TEST(HistoryBlocks, AnyBlockLengthGivesBitIdenticalRuns) {
    const Outcome whole = run(neighbor::PairChunks::max_block_pairs, 1);
    // The sample must exercise the blocks: several chunks, builds, contacts with history.
    EXPECT_GE(whole.chunks, 6u);
    EXPECT_EQ(whole.blocks, whole.chunks);
    EXPECT_GE(whole.builds, 4u);
    std::size_t with_history = 0;
    for (const PairHistory& h : whole.histories)
        with_history += h.history.tangential_strain_energy != 0.0;
    EXPECT_GT(with_history, 1000u);
    {
        SCOPED_TRACE("blocks of 37 pairs, 2 threads, restored into blocks of 65,535");
        const Outcome small = run(37, 2, neighbor::PairChunks::max_block_pairs);
        EXPECT_GT(small.blocks, 10 * small.chunks);
        expect_identical(whole, small);
    }
    {
        SCOPED_TRACE("blocks of one pair, 3 threads, restored into blocks of 5");
        expect_identical(whole, run(1, 3, 5));
    }
    {
        SCOPED_TRACE("blocks of 65,535 pairs, 2 threads, restored into blocks of 37");
        expect_identical(whole, run(neighbor::PairChunks::max_block_pairs, 2, 37));
    }
}

}  // namespace
}  // namespace grainlab::engine
