// libFuzzer target: io::read_stl, the reader of [[meshes]] stl = "FILE", and the
// TriangleMesh the scenario reader builds from its facets (welded corners, edges, normals).
#include "fuzz_support.hpp"
#include "grainlab/boundary/triangle_mesh.hpp"
#include "grainlab/io/stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace grainlab;
    const std::string path = fuzz::write_input("mesh.stl", fuzz::as_text(data, size)).string();
    fuzz::expect_input_error_at_most("read_stl", {path}, [&] {
        boundary::TriangleMesh mesh(io::read_stl(path));
        (void)mesh;
    });
    return 0;
}
