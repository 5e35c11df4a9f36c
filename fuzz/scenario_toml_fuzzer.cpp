// libFuzzer target: io::read_scenario, the reader of the scenario TOML (units, gradings,
// walls, meshes, stages). The scenario's folder also holds a valid particle CSV, STL and
// saved state under the names the seed corpus uses (particles.csv, mesh.stl, sample.state),
// so that inputs naming them get past the file checks into the rest of the scenario. (The
// scenario reader reads the STL; the CSV and the state are read when the run is prepared.)
#include <fstream>
#include <iterator>

#include "fuzz_support.hpp"
#include "grainlab/io/scenario.hpp"

namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "grainlab fuzz: cannot open %s\n", path.c_str());
        std::abort();
    }
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    using namespace grainlab;
    const std::string dir = GRAINLAB_FUZZ_DIR "/scenario/";
    for (const char* name : {"particles.csv", "mesh.stl", "sample.state"})
        fuzz::write_input(name, read_file(dir + name));
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace grainlab;
    const std::filesystem::path path =
        fuzz::write_input("scenario.toml", fuzz::as_text(data, size));
    // A message may name the scenario or a file it names (an STL's own errors name the STL).
    const std::string scenario = path.string(), folder = fuzz::scratch_folder().string();
    fuzz::expect_input_error_at_most("read_scenario", {scenario, folder},
                                     [&] { io::read_scenario(path); });
    return 0;
}
