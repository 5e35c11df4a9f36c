#include "grainlab/io/rose_csv.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "grainlab/io/atomic_file.hpp"

namespace grainlab::io {

const char* rose_plane_name(analysis::RosePlane plane) {
    switch (plane) {
        case analysis::RosePlane::xy: return "xy";
        case analysis::RosePlane::xz: return "xz";
        case analysis::RosePlane::yz: return "yz";
    }
    return "?";
}

void write_rose_csv(const std::filesystem::path& path,
                    std::span<const analysis::RoseDiagram> diagrams) {
    std::filesystem::create_directories(path.parent_path());
    AtomicFile file(path);
    std::ostream& out = file.stream();
    out << "plane,bin,angle_lo_deg,angle_hi_deg,contacts,mean_normal_force,"
           "mean_tangential_force,mean_force_ratio,sliding,sliding_fraction,"
           "friction_dissipation\n";
    constexpr double width = analysis::RoseDiagram::bin_width_degrees;
    for (const analysis::RoseDiagram& rose : diagrams)
        for (std::size_t k = 0; k < rose.bins.size(); ++k) {
            const analysis::RoseBin& b = rose.bins[k];
            fmt::print(out, "{},{},{},{},{},{},{},{},{},{},{}\n", rose_plane_name(rose.plane), k,
                       width * static_cast<double>(k), width * static_cast<double>(k + 1),
                       b.contacts, b.mean_normal_force, b.mean_tangential_force,
                       b.mean_force_ratio, b.sliding, b.sliding_fraction, b.friction_dissipation);
        }
    file.commit();
}

}  // namespace grainlab::io
