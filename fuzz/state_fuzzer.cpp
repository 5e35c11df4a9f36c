// libFuzzer target: the reader of saved states, Simulation::restore_state (a state sample,
// --resume) and Simulation::particles_of_state. A state is a checked record (its CRC-32C in a
// trailer), which a random change almost never passes; so each input is read twice: as it
// is (the trailer check) and as the content of a record given its correct trailer (the
// parser behind it). The corpus holds contents, i.e. state files without their 20-byte
// trailer. The states are restored into fresh copies of two simulations built from
// fuzz/state/*.toml as the program builds them: a periodic cell, and plane, cylinder and
// mesh walls (a state is only read into a simulation with the same law, walls and
// materials). A state that is restored is then stepped twice, the second step observed.
#include <memory>
#include <sstream>
#include <vector>

#include "fuzz_support.hpp"
#include "grainlab/core/checked_record.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/sample_builder.hpp"

namespace {

using grainlab::engine::Simulation;

std::vector<std::unique_ptr<Simulation>>& prototypes() {
    static std::vector<std::unique_ptr<Simulation>> simulations;
    return simulations;
}

void restore(const Simulation& prototype, const std::string& bytes) {
    using namespace grainlab;
    const std::string source = "fuzzed.state";
    fuzz::expect_input_error_at_most("restore_state", {source}, [&] {
        Simulation simulation = prototype;
        std::istringstream in(bytes);
        simulation.restore_state(in, source);
        // A restored state must step (engine/simulation_state.cpp checks what the step
        // indexes with); one that is consistent but physically absurd may blow up, which the
        // step diagnoses as a NumericalError.
        try {
            for (int k = 0; k < 2; ++k) simulation.step(k == 1);
        } catch (const NumericalError&) {
        }
    });
    fuzz::expect_input_error_at_most("particles_of_state", {source}, [&] {
        std::istringstream in(bytes);
        Simulation::particles_of_state(in, source, prototype.materials());
    });
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    using namespace grainlab;
    for (const char* name : {"periodic.toml", "walls.toml"}) {
        try {
            const io::Scenario scenario =
                io::read_scenario(GRAINLAB_FUZZ_DIR "/state/" + std::string(name));
            prototypes().push_back(std::move(lab::prepare_run(scenario).simulation));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "grainlab fuzz: cannot build the simulation of %s: %s\n", name,
                         e.what());
            std::abort();
        }
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace grainlab;
    const std::string_view content = fuzz::as_text(data, size);
    std::ostringstream record;
    write_checked_record(record, content);
    for (const auto& prototype : prototypes()) {
        restore(*prototype, std::string(content));
        restore(*prototype, record.str());
    }
    return 0;
}
