// A saved state whose content was changed and given a matching checksum (what a fuzzer
// forges, or a program that writes states of its own) is restored or refused with an
// InputError, never read into undefined behaviour, neither while it is read nor in the steps
// that follow: each byte of a small state set to 63 (neither 0 nor 1, so a flag byte is
// caught as such) and to 255 (a count far beyond the file, a negative NaN in the top byte of
// a double), the record re-framed with a valid CRC-32C, then three steps. A state that is
// consistent but physically absurd may end those steps with a NumericalError, its diagnosis.
// Two states: a periodic cell (pair lists, chunks, history pools) and spheres between a
// plane, a cylinder and a mesh wall (the wall candidate lists). The sanitizer build runs
// this test too, so an out-of-range read that does not crash still fails it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>

#include "grainlab/boundary/triangle_mesh.hpp"
#include "grainlab/core/checked_record.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "grainlab/neighbor/packed_partner.hpp"
#include "support/lattice_packing.hpp"
#include "support/property_fixtures.hpp"
#include "support/test_materials.hpp"

namespace grainlab::engine {
namespace {

constexpr std::size_t trailer_bytes = 20;  // core/checked_record.hpp

SimulationSettings settings_for(const std::vector<contact::Material>& materials,
                                const ParticleStore& particles) {
    SimulationSettings s;
    s.time_step =
        0.2 * estimate_time_step(contact::LawKind::hertz_mindlin, materials, particles).stable;
    return s;
}

Simulation small_periodic_simulation() {
    testing::LatticeSpec spec;
    spec.cells_per_side = 3;  // 27 spheres: the smallest cell the periodic images allow
    spec.spacing_ratio = 2.05;
    const auto sample = testing::lattice_sample(spec);
    const std::vector<contact::Material> materials{testing::grain({})};
    return Simulation(sample.particles, materials, contact::LawKind::hertz_mindlin,
                      settings_for(materials, sample.particles), sample.box);
}

// Four spheres of radius 1 mm in a square on a floor (plane wall), inside a cylinder that
// touches them, under a mesh ceiling that touches them, overlapping by 1 um (the ceiling by
// half of it, so that the spheres are pushed up on balance).
Simulation small_walled_simulation() {
    constexpr double r = 1e-3, overlap = 1e-6;
    ParticleStore p;
    for (double x : {-r, r})
        for (double y : {-r, r}) p.add_sphere({x, y, r - overlap}, r, 2650.0, 0);
    const std::vector<contact::Material> materials = testing::grain_and_frictionless_wall({});
    const double cylinder = std::sqrt(2.0) * r + r - overlap;
    const double ceiling = 2 * r - 1.5 * overlap;
    boundary::MeshWall top("ceiling",
                           boundary::TriangleMesh(boundary::TriangleMesh::rectangle(
                               {-3 * r, -3 * r, ceiling}, {0, 6 * r, 0}, {6 * r, 0, 0})),
                           1);
    return Simulation(p, materials, contact::LawKind::hertz_mindlin, settings_for(materials, p),
                      std::nullopt, {testing::plane_wall("floor", {0, 0, 0}, {0, 0, 1}, {}, 1)},
                      {boundary::CylinderWall("side", {0, 0, 0}, cylinder, 0.0, 1)}, {top});
}

struct ForgeryCount {
    std::size_t refused = 0, flags = 0;
};

ForgeryCount forge_every_byte(const std::function<Simulation()>& make) {
    Simulation sim = make();
    for (int k = 0; k < 5; ++k) sim.step(false);
    std::ostringstream saved;
    sim.save_state(saved);
    const std::string content = saved.str().substr(0, saved.str().size() - trailer_bytes);
    ForgeryCount count;
    for (std::size_t at = 0; at < content.size(); ++at)
        for (unsigned char forged : {63, 255}) {
            std::string changed = content;
            if (static_cast<unsigned char>(changed[at]) == forged) continue;
            changed[at] = static_cast<char>(forged);
            std::ostringstream record;
            write_checked_record(record, changed);
            Simulation target = make();
            std::istringstream in(record.str());
            try {
                target.restore_state(in, "forged");
                for (int k = 0; k < 3; ++k) target.step(false);
            } catch (const NumericalError&) {
                // a forged velocity or force may blow up: diagnosed, not misread
            } catch (const InputError& e) {
                ++count.refused;
                count.flags += std::string(e.what()).find("a flag of value 63") != std::string::npos;
            }
        }
    return count;
}

TEST(StateForgery, AForgedPeriodicStateIsRestoredOrRefusedNeverMisread) {
    const ForgeryCount count = forge_every_byte(small_periodic_simulation);
    EXPECT_GT(count.refused, 0u);
    EXPECT_GT(count.flags, 0u) << "no flag byte was caught as such";
}

TEST(StateForgery, AForgedStateWithWallsIsRestoredOrRefusedNeverMisread) {
    {
        Simulation sim = small_walled_simulation();
        sim.step(false);
        const auto walls = sim.wall_readings();  // floor, side, ceiling
        ASSERT_EQ(walls.size(), 3u);
        for (const WallReading& w : walls) ASSERT_EQ(w.contacts, 4u) << w.name;
    }
    EXPECT_GT(forge_every_byte(small_walled_simulation).refused, 0u);
}

TEST(StateForgery, AStateWhoseListsPointOutsideItsParticlesIsRefusedWithTheReason) {
    // The pair list's first partner set to a particle beyond the 27, checksum made valid.
    Simulation sim = small_periodic_simulation();
    sim.step(false);
    std::ostringstream saved;
    sim.save_state(saved);
    std::string content = saved.str().substr(0, saved.str().size() - trailer_bytes);
    // Every 4-byte word that reads as a packed partner of particle 26 (neighbor/
    // packed_partner.hpp) becomes one of particle 1000, its image kept; one of them is in
    // the pair list.
    std::size_t replaced = 0;
    for (std::size_t at = 0; at + 4 <= content.size(); ++at) {
        std::uint32_t word;
        std::memcpy(&word, content.data() + at, 4);
        if (neighbor::partner_index(word) != 26 || neighbor::partner_image(word) >= 27) continue;
        std::string changed = content;
        const std::uint32_t beyond = (word & ~neighbor::partner_index_mask) | 1000;
        std::memcpy(changed.data() + at, &beyond, 4);
        std::ostringstream record;
        write_checked_record(record, changed);
        std::istringstream in(record.str());
        Simulation target = small_periodic_simulation();
        try {
            target.restore_state(in, "forged");
        } catch (const InputError& e) {
            replaced += std::string(e.what()).find("a pair with particle 1000 of 27") !=
                        std::string::npos;
        }
    }
    EXPECT_GT(replaced, 0u) << "no partner index beyond the particles was named as such";
}

}  // namespace
}  // namespace grainlab::engine
