#include "grainlab/io/pvd_collection.hpp"

#include <fmt/format.h>

#include <iterator>

#include "grainlab/io/atomic_file.hpp"

namespace grainlab::io {

void PvdCollection::add(double time, const std::vector<std::string>& files) {
    for (std::size_t part = 0; part < files.size(); ++part)
        datasets_.push_back({time, part, files[part]});
    fmt::memory_buffer text;
    auto to = std::back_inserter(text);
    fmt::format_to(to,
                   "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                   "byte_order=\"LittleEndian\">\n<Collection>\n");
    // File names are stage names plus digits (file-name safe), so they need no XML escaping.
    for (const DataSet& d : datasets_)
        fmt::format_to(to, "<DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"/>\n",
                       d.time, d.part, d.file);
    fmt::format_to(to, "</Collection>\n</VTKFile>\n");
    write_file_atomically(file_, fmt::to_string(text));
}

}  // namespace grainlab::io
