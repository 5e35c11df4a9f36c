#pragma once
// Finds overlapping spheres in a given packing (an imported CSV, say) in O(N) with a cell
// grid, through periodic images where the box is periodic.
#include <functional>
#include <optional>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

struct Overlap {
    std::size_t first = 0, second = 0;  // indices into the input, first < second
    double overlap = 0.0;               // r_first + r_second - distance, m
};

// The overlap of bodies i and j whose bounding spheres of `radii` overlap, j's image at
// `separation` from i (x_j - x_i); 0 or less when they do not touch. Bodies other than
// spheres (2D ellipses) pass their own; spheres and discs are r_i + r_j - |separation|.
using PairOverlap = std::function<double(std::size_t i, std::size_t j, const Vec3& separation)>;

// The overlap with the smallest `second`, then the smallest `first`, among pairs that
// overlap by more than `tolerance` times the smaller radius (to forgive the round-off of
// coordinates printed with few digits); nullopt when there is none.
std::optional<Overlap> find_overlap(const std::vector<Vec3>& positions,
                                    const std::vector<double>& radii,
                                    const std::optional<boundary::PeriodicBox>& box,
                                    double tolerance = 1e-6,
                                    const PairOverlap& overlap_of = nullptr);

}  // namespace grainlab::prep
