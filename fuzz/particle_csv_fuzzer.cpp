// libFuzzer target: io::read_particle_csv, the reader of [sample] csv = "FILE".
#include "fuzz_support.hpp"
#include "grainlab/io/particle_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace grainlab;
    const std::string path = fuzz::write_input("particles.csv", fuzz::as_text(data, size)).string();
    fuzz::expect_input_error_at_most("read_particle_csv", {path},
                                     [&] { io::read_particle_csv(path); });
    return 0;
}
