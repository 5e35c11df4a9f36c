#pragma once
// Finds overlapping spheres in a given packing (an imported CSV, say) in O(N) with a cell
// grid, through periodic images where the box is periodic.
#include <optional>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

struct Overlap {
    std::size_t first = 0, second = 0;  // indices into the input, first < second
    double overlap = 0.0;               // r_first + r_second - distance, m
};

// The overlap with the smallest `second`, then the smallest `first`, among pairs that
// overlap by more than `tolerance` times the smaller radius (to forgive the round-off of
// coordinates printed with few digits); nullopt when there is none.
std::optional<Overlap> find_overlap(const std::vector<Vec3>& positions,
                                    const std::vector<double>& radii,
                                    const std::optional<boundary::PeriodicBox>& box,
                                    double tolerance = 1e-6);

}  // namespace grainlab::prep
