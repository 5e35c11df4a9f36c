#include "grainlab/io/vtk_xml.hpp"

namespace grainlab::io::vtk {

void begin_file(fmt::memory_buffer& out, std::string_view type) {
    fmt::format_to(std::back_inserter(out),
                   "<?xml version=\"1.0\"?>\n<VTKFile type=\"{0}\" version=\"1.0\" "
                   "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<{0}>\n",
                   type);
}

void end_file(fmt::memory_buffer& out, std::string_view type) {
    fmt::format_to(std::back_inserter(out), "</{}>\n</VTKFile>\n", type);
}

void data_array(fmt::memory_buffer& out, std::string_view name, std::span<const Vec3> values) {
    auto to = std::back_inserter(out);
    fmt::format_to(to,
                   "<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" "
                   "format=\"ascii\">\n",
                   name);
    for (const Vec3& v : values) fmt::format_to(to, "{} {} {}\n", v.x, v.y, v.z);
    fmt::format_to(to, "</DataArray>\n");
}

}  // namespace grainlab::io::vtk
