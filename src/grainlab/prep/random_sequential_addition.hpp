#pragma once
// Random sequential addition, the placement behind the random gas and the sample
// preparation: spheres, largest first, each tried at uniformly random centres until one lies
// inside the domain and overlaps no sphere placed before it (through periodic images too).
// The same radii, domain and stream give the same centres on every platform.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/core/vec3.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::prep {

// A vertical circular bound (axis along z): centres keep radius - r from the axis.
struct CircularBound {
    double centre_x = 0.0, centre_y = 0.0;
    double radius = 0.0;
};

struct AdditionDomain {
    // Centres are drawn in [lo, hi] along wrapping (periodic, period hi - lo) axes and in
    // [lo + r, hi - r] along the others.
    Vec3 lo, hi;
    std::array<bool, 3> wrap{};
    std::vector<boundary::PlaneWall> walls;  // a centre keeps r on the walls' positive side
    std::optional<CircularBound> circle;     // and r inside this circle
    double volume = 0.0;                     // m^3, for the solid fraction in messages
    // 2D: discs in the plane z = 0 (lo.z and hi.z are ignored, two uniforms per attempt,
    // `volume` is the region's area and the solid fraction an area fraction).
    bool planar = false;
};

// Throws InputError when a non-wrapping axis of the domain is narrower than `diameter`.
void require_room_for(const AdditionDomain& domain, double diameter);

// Centres for `radii` (sorted largest first), drawing three uniforms (two if planar) per attempt from
// `random`. Throws InputError when there is no room for the largest sphere (require_room_for)
// or when `attempts_per_sphere` tries in a row fail: the message says how many spheres fitted
// and the solid fraction reached.
std::vector<Vec3> add_spheres_at_random(const AdditionDomain& domain, std::span<const double> radii,
                                        std::size_t attempts_per_sphere, RandomStream& random);

}  // namespace grainlab::prep
