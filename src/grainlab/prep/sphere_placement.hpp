#pragma once
// Random non-overlapping placement of a given list of radii (drawn from a grading, say) in a
// box between walls, inside a vertical cylinder, or in a periodic cell, by random sequential
// addition, largest first (random_sequential_addition.hpp). Radii may be scaled down for
// placement (radius_factor < 1) so that a dense sample can be reached by growing them later
// (paper 000 inserts at half size; paper 001 expands radii to a target porosity).
//
//   RandomStream random(seed);
//   const auto diameters = draw_diameters(grading, count, random);
//   PlacementRequest request{radii_of(diameters), CylinderRegion{{0, 0, 0}, 0.025, 0.0, 0.1}};
//   request.radius_factor = 0.5;
//   const Placement placement = place_spheres(request, random);  // same stream, continued
#include <cstddef>
#include <span>
#include <variant>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/vec3.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::prep {

// An axis-aligned box with a wall on each face: spheres lie wholly inside it.
struct BoxRegion {
    Vec3 min, max;  // m
};

// The inside of a vertical cylinder (axis along z) between two heights: spheres lie wholly
// inside its inner surface and between the planes z = z_min and z = z_max.
struct CylinderRegion {
    Vec3 axis_point;      // a point of the axis (its z is irrelevant), as in boundary::CylinderWall
    double radius = 0.0;  // m
    double z_min = 0.0, z_max = 0.0;  // m
};

// A periodic cell: along periodic axes spheres may cross the faces (no overlap with the
// images either) and centres are wrapped into the cell; along the others they lie inside.
struct PeriodicRegion {
    boundary::PeriodicBox box;
};

using PlacementRegion = std::variant<BoxRegion, CylinderRegion, PeriodicRegion>;

struct PlacementRequest {
    std::vector<double> radii;  // m, full size, any order
    PlacementRegion region;
    double radius_factor = 1.0;               // spheres are placed at radius_factor x radius
    std::size_t attempts_per_sphere = 10000;  // failed tries in a row before giving up
};

struct PlacedSphere {
    Vec3 position;
    double radius = 0.0;     // as placed: radius_factor x the requested radius
    std::size_t source = 0;  // index into PlacementRequest::radii
};

struct Placement {
    std::vector<PlacedSphere> spheres;  // largest first (ties in request order)
    double region_volume = 0.0;         // m^3
    double solid_fraction = 0.0;        // placed spheres' volume / region volume
    // The solid fraction once grown to full size: solid_fraction / radius_factor^3.
    double solid_fraction_at_full_size = 0.0;
};

// Radii from diameters (d / 2 each), for feeding draw_diameters into a request.
std::vector<double> radii_of(std::span<const double> diameters);

double region_volume(const PlacementRegion& region);

// Places every sphere, drawing from `random` (pass the stream that drew the diameters, so
// that one seed fixes the whole sample). Throws InputError for an invalid region, radius or
// radius factor, for a region narrower than the largest placed diameter, and when the
// spheres cannot all be placed: the message says how many fitted and the solid fraction
// reached.
Placement place_spheres(const PlacementRequest& request, RandomStream& random);

}  // namespace grainlab::prep
