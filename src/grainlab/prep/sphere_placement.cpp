#include "grainlab/prep/sphere_placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/random_sequential_addition.hpp"

namespace grainlab::prep {
namespace {

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;  // clang 14 does not deduce aggregates' arguments

void require_extent(double lo, double hi, const char* region, const char* axis) {
    if (!(hi > lo) || !std::isfinite(hi - lo))
        throw InputError(fmt::format("{} region: expected {}_min < {}_max, found {} and {} m",
                                     region, axis, axis, lo, hi));
}

AdditionDomain domain_of(const PlacementRegion& region) {
    AdditionDomain d;
    std::visit(Overloaded{
                   [&](const BoxRegion& b) {
                       for (int a = 0; a < 3; ++a) {
                           const char axis[2] = {"xyz"[a], '\0'};
                           require_extent(b.min[a], b.max[a], "box", axis);
                       }
                       d.lo = b.min;
                       d.hi = b.max;
                   },
                   [&](const CylinderRegion& c) {
                       if (!(c.radius > 0.0) || !std::isfinite(c.radius))
                           throw InputError(fmt::format(
                               "cylinder region: the radius must be a positive length in m, "
                               "found {}",
                               c.radius));
                       require_extent(c.z_min, c.z_max, "cylinder", "z");
                       const double cx = c.axis_point.x, cy = c.axis_point.y;
                       d.lo = {cx - c.radius, cy - c.radius, c.z_min};
                       d.hi = {cx + c.radius, cy + c.radius, c.z_max};
                       d.circle = CircularBound{cx, cy, c.radius};
                   },
                   [&](const PeriodicRegion& p) {
                       for (int a = 0; a < 3; ++a)
                           if (!(p.box.length[a] > 0.0) || !std::isfinite(p.box.length[a]))
                               throw InputError(fmt::format(
                                   "periodic region: the cell length along {} must be positive, "
                                   "found {} m",
                                   "xyz"[a], p.box.length[a]));
                       d.lo = p.box.origin;
                       d.hi = p.box.origin + p.box.length;
                       d.wrap = p.box.periodic;
                   },
               },
               region);
    d.volume = region_volume(region);
    return d;
}

}  // namespace

std::vector<double> radii_of(std::span<const double> diameters) {
    std::vector<double> radii(diameters.size());
    std::transform(diameters.begin(), diameters.end(), radii.begin(),
                   [](double d) { return 0.5 * d; });
    return radii;
}

double region_volume(const PlacementRegion& region) {
    return std::visit(Overloaded{
                          [](const BoxRegion& b) {
                              return (b.max.x - b.min.x) * (b.max.y - b.min.y) *
                                     (b.max.z - b.min.z);
                          },
                          [](const CylinderRegion& c) {
                              return std::numbers::pi * c.radius * c.radius * (c.z_max - c.z_min);
                          },
                          [](const PeriodicRegion& p) { return p.box.volume(); },
                      },
                      region);
}

Placement place_spheres(const PlacementRequest& request, RandomStream& random) {
    const double factor = request.radius_factor;
    if (!(factor > 0.0) || !std::isfinite(factor))
        throw InputError(
            fmt::format("the radius factor must be positive, found {}", request.radius_factor));
    for (std::size_t i = 0; i < request.radii.size(); ++i)
        if (!(request.radii[i] > 0.0) || !std::isfinite(request.radii[i]))
            throw InputError(fmt::format("radius {} must be a positive length in m, found {}",
                                         i + 1, request.radii[i]));
    const AdditionDomain domain = domain_of(request.region);

    // Largest first: big spheres are the hardest to fit once the region fills up.
    std::vector<std::size_t> order(request.radii.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return request.radii[a] > request.radii[b];
    });
    std::vector<double> placed_radii(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        placed_radii[k] = factor * request.radii[order[k]];

    const std::vector<Vec3> centres =
        add_spheres_at_random(domain, placed_radii, request.attempts_per_sphere, random);

    Placement placement;
    placement.region_volume = domain.volume;
    placement.spheres.reserve(order.size());
    const auto* periodic = std::get_if<PeriodicRegion>(&request.region);
    double solid_volume = 0.0;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const double r = placed_radii[k];
        placement.spheres.push_back(
            {periodic ? periodic->box.wrap(centres[k]) : centres[k], r, order[k]});
        solid_volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
    placement.solid_fraction = solid_volume / domain.volume;
    placement.solid_fraction_at_full_size = placement.solid_fraction / (factor * factor * factor);
    return placement;
}

}  // namespace grainlab::prep
