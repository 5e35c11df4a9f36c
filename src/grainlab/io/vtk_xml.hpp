#pragma once
// The pieces of VTK's XML file formats (https://docs.vtk.org/en/latest/design_documents/
// VTKFileFormats.html) that the snapshot writers share: the file envelope and ASCII data
// arrays. Floating-point values are written as the shortest text that reads back to the
// same double.
#include <fmt/format.h>

#include <concepts>
#include <cstdint>
#include <iterator>
#include <span>
#include <string_view>

#include "grainlab/core/vec3.hpp"

namespace grainlab::io::vtk {

template <class T>
constexpr const char* type_name() {
    if constexpr (std::same_as<T, double>)
        return "Float64";
    else if constexpr (std::same_as<T, std::uint8_t>)
        return "UInt8";
    else if constexpr (std::same_as<T, std::uint16_t>)
        return "UInt16";
    else if constexpr (std::same_as<T, std::uint32_t>)
        return "UInt32";
    else if constexpr (std::same_as<T, std::int32_t>)
        return "Int32";
    else if constexpr (std::same_as<T, std::int64_t>)
        return "Int64";
    else
        static_assert(sizeof(T) == 0, "no VTK type for this element type");
}

// `<VTKFile type="..."><type>` ... `</type></VTKFile>`.
void begin_file(fmt::memory_buffer& out, std::string_view type);
void end_file(fmt::memory_buffer& out, std::string_view type);

// A DataArray of `components` values per tuple, one tuple per line.
template <class T>
void data_array(fmt::memory_buffer& out, std::string_view name, std::span<const T> values,
                int components = 1) {
    auto to = std::back_inserter(out);
    fmt::format_to(to,
                   "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                   "format=\"ascii\">\n",
                   type_name<T>(), name, components);
    for (std::size_t k = 0; k < values.size(); ++k)
        fmt::format_to(to, "{}{}", values[k], (k + 1) % components == 0 ? '\n' : ' ');
    fmt::format_to(to, "</DataArray>\n");
}

// Three Float64 components per vector.
void data_array(fmt::memory_buffer& out, std::string_view name, std::span<const Vec3> values);

}  // namespace grainlab::io::vtk
