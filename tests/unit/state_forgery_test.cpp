// A saved state whose content was changed and given a matching checksum (what a fuzzer
// forges, or a program that writes states of its own) is restored or refused with an
// InputError, never read into undefined behaviour: each byte of a small state set to 63
// (neither 0 nor 1, so a flag byte is caught as such) and to 255 (a count far beyond the
// file), the record re-framed with a valid CRC-32C. At least one of those is refused as a
// flag "of value 63", and none crashes (the sanitizer build runs this test too).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "grainlab/core/checked_record.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/lattice_packing.hpp"
#include "support/test_materials.hpp"

namespace grainlab::engine {
namespace {

constexpr std::size_t trailer_bytes = 20;  // core/checked_record.hpp

Simulation small_periodic_simulation() {
    testing::LatticeSpec spec;
    spec.cells_per_side = 3;  // 27 spheres: the smallest cell the periodic images allow
    spec.spacing_ratio = 2.05;
    const auto sample = testing::lattice_sample(spec);
    const std::vector<contact::Material> materials{testing::grain({})};
    SimulationSettings s;
    s.time_step =
        0.2 * estimate_time_step(contact::LawKind::hertz_mindlin, materials, sample.particles).stable;
    return Simulation(sample.particles, materials, contact::LawKind::hertz_mindlin, s, sample.box);
}

TEST(StateForgery, AForgedStateIsRestoredOrRefusedNeverMisread) {
    Simulation sim = small_periodic_simulation();
    for (int k = 0; k < 5; ++k) sim.step(false);
    std::ostringstream saved;
    sim.save_state(saved);
    const std::string content = saved.str().substr(0, saved.str().size() - trailer_bytes);
    std::size_t refused = 0, flags = 0;
    for (std::size_t at = 0; at < content.size(); ++at)
        for (unsigned char forged : {63, 255}) {
            std::string changed = content;
            if (static_cast<unsigned char>(changed[at]) == forged) continue;
            changed[at] = static_cast<char>(forged);
            std::ostringstream record;
            write_checked_record(record, changed);
            Simulation target = small_periodic_simulation();
            std::istringstream in(record.str());
            try {
                target.restore_state(in, "forged");
            } catch (const InputError& e) {
                ++refused;
                flags += std::string(e.what()).find("a flag of value 63") != std::string::npos;
            }
        }
    EXPECT_GT(refused, 0u);
    EXPECT_GT(flags, 0u) << "no flag byte was caught as such";
}

}  // namespace
}  // namespace grainlab::engine
