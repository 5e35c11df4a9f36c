#pragma once
// Bodies of the plane in rows (paper 003, section 4.1: "generated in space above the hopper in
// rows with each particle having a random initial rotation"): `count` bodies of bounding radius
// r on a square lattice of pitch 2 r (1 + gap) across the region's width, filled row by row
// from its floor up, left to right; bounding circles apart, so no two bodies overlap whatever
// their orientations. Orientations uniform in [0, pi) from the seed (an ellipse turned by pi
// is the same ellipse); the same request and seed give the same rows on any platform.
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

struct RowsRequest {
    std::size_t count = 0;
    double bounding_radius = 0.0;
    Vec3 region_min, region_max;  // x and y used; z ignored
    double gap = 0.05;            // between bounding circles, in diameters
    std::uint64_t seed = 1;
};

struct PlacedBody {
    Vec3 position;
    double orientation = 0.0;  // rad
};

// Throws InputError when the rows do not fit the region, naming how many do.
std::vector<PlacedBody> place_in_rows(const RowsRequest& request);

}  // namespace grainlab::prep
