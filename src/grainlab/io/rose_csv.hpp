#pragma once
// Rose diagrams as a long-format CSV (docs/output.md): one row per plane and bin,
//   plane,bin,angle_lo_deg,angle_hi_deg,contacts,mean_normal_force,mean_tangential_force,
//   mean_force_ratio,sliding,sliding_fraction,friction_dissipation
// the planes given (xy, xz, yz in that order; a 2D stage's xy alone), bins 0-17 of 10 degrees
// (analysis/rose_diagram.hpp).
// Written as NAME.partial and renamed when complete; the folder is created.
#include <array>
#include <filesystem>
#include <span>

#include "grainlab/analysis/rose_diagram.hpp"

namespace grainlab::io {

const char* rose_plane_name(analysis::RosePlane plane);

void write_rose_csv(const std::filesystem::path& path,
                    std::span<const analysis::RoseDiagram> diagrams);

}  // namespace grainlab::io
