#pragma once
// A random non-overlapping gas by random sequential addition: radii drawn uniformly in
// [radius_min, radius_max] and placed largest first, each at uniformly random positions
// until one overlaps neither a placed sphere (through periodic images too) nor a wall.
// A cell grid keeps it O(N) (random_sequential_addition.hpp). The same request and seed give
// the same gas on any platform.
#include <cstdint>
#include <optional>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

struct GasRequest {
    std::size_t count = 0;
    double radius_min = 0.0, radius_max = 0.0;
    Vec3 region_min, region_max;  // spheres lie inside it (they may cross periodic faces)
    double speed = 0.0;           // each sphere gets this speed in a random direction
    std::uint64_t seed = 1;
    std::optional<boundary::PeriodicBox> box;  // along periodic axes the region must lie in it
    std::vector<boundary::PlaneWall> walls;    // spheres stay clear of these planes
    std::size_t attempts_per_sphere = 10000;   // failed tries in a row before giving up
    bool planar = false;  // 2D: discs at z = 0 moving in the plane (region z ignored)
};

struct GasParticle {
    Vec3 position;
    double radius = 0.0;
    Vec3 velocity;
};

// Throws InputError when the request is inconsistent or cannot be placed; the message says
// how many spheres fitted and the solid fraction reached.
std::vector<GasParticle> place_random_gas(const GasRequest& request);

}  // namespace grainlab::prep
