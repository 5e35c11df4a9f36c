#include "grainlab/io/vtk_particles_writer.hpp"

#include <cstdint>
#include <numeric>
#include <vector>

#include "grainlab/io/vtk_xml.hpp"

namespace grainlab::io {
namespace {

template <class T>
std::vector<T> in_order(const std::vector<T>& values, const std::vector<std::size_t>& order) {
    std::vector<T> out;
    out.reserve(order.size());
    for (std::size_t i : order) out.push_back(values[i]);
    return out;
}

}  // namespace

void write_vtk_particles(std::ostream& out, const ParticleStore& p) {
    const std::vector<std::size_t> order = p.id_order();
    const auto n = static_cast<std::int64_t>(order.size());
    fmt::memory_buffer text;
    vtk::begin_file(text, "UnstructuredGrid");
    fmt::format_to(std::back_inserter(text),
                   "<Piece NumberOfPoints=\"{0}\" NumberOfCells=\"{0}\">\n", n);
    fmt::format_to(std::back_inserter(text),
                   "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
    vtk::data_array<ParticleId>(text, "id", in_order(p.id, order));
    vtk::data_array<double>(text, "radius", in_order(p.radius, order));
    vtk::data_array(text, "velocity", in_order(p.velocity, order));
    vtk::data_array(text, "angular_velocity", in_order(p.angular_velocity, order));
    vtk::data_array(text, "force", in_order(p.force, order));
    vtk::data_array<std::uint16_t>(text, "material", in_order(p.material, order));
    if (p.ellipses()) {  // 2D ellipses: radius is the semi-major axis at `orientation` from x
        vtk::data_array<double>(text, "semi_minor", in_order(p.semi_minor, order));
        vtk::data_array<double>(text, "orientation", in_order(p.orientation, order));
    }
    fmt::format_to(std::back_inserter(text), "</PointData>\n<Points>\n");
    vtk::data_array(text, "position", in_order(p.position, order));
    fmt::format_to(std::back_inserter(text), "</Points>\n<Cells>\n");
    std::vector<std::int64_t> connectivity(order.size());
    std::iota(connectivity.begin(), connectivity.end(), std::int64_t{0});
    std::vector<std::int64_t> offsets(order.size());
    std::iota(offsets.begin(), offsets.end(), std::int64_t{1});
    constexpr std::uint8_t vtk_vertex = 1;
    vtk::data_array<std::int64_t>(text, "connectivity", connectivity);
    vtk::data_array<std::int64_t>(text, "offsets", offsets);
    vtk::data_array<std::uint8_t>(text, "types",
                                  std::vector<std::uint8_t>(order.size(), vtk_vertex));
    fmt::format_to(std::back_inserter(text), "</Cells>\n</Piece>\n");
    vtk::end_file(text, "UnstructuredGrid");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace grainlab::io
