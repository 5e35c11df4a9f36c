#include "grainlab/prep/random_sequential_addition.hpp"

#include <fmt/format.h>

#include <numbers>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/sphere_extent_grid.hpp"

namespace grainlab::prep {
namespace {

// The body's volume, or its area in 2D (the domain's volume is then its area too).
double body_volume(double r, bool planar) {
    return planar ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

bool inside_bounds(const AdditionDomain& domain, const Vec3& x, double r) {
    for (const auto& w : domain.walls)
        if (w.distance(x) < r) return false;
    if (const auto& c = domain.circle) {
        // Squared distances: exact IEEE operations, so the same verdict on every platform.
        const double dx = x.x - c->centre_x, dy = x.y - c->centre_y, reach = c->radius - r;
        return dx * dx + dy * dy <= reach * reach;
    }
    return true;
}

}  // namespace

void require_room_for(const AdditionDomain& domain, double diameter) {
    for (int a = 0; a < (domain.planar ? 2 : 3); ++a)
        if (!domain.wrap[a] && domain.hi[a] - domain.lo[a] < diameter)
            throw InputError(fmt::format(
                "the region is {} m wide along {}, narrower than the largest diameter {} m",
                domain.hi[a] - domain.lo[a], "xyz"[a], diameter));
}

std::vector<Vec3> add_spheres_at_random(const AdditionDomain& domain, std::span<const double> radii,
                                        std::size_t attempts_per_sphere, RandomStream& random) {
    if (radii.empty()) return {};
    require_room_for(domain, 2.0 * radii.front());
    Vec3 lo = domain.lo, hi = domain.hi;
    if (domain.planar) lo.z = hi.z = 0.0;

    // Cells sized to the median sphere; the few large spheres are listed in many cells.
    const double typical_radius = radii[radii.size() / 2];
    SphereExtentGrid grid(lo, hi, domain.wrap, 2.0 * typical_radius, 8 * radii.size() + 64);
    std::vector<Vec3> centres;
    centres.reserve(radii.size());
    double placed_volume = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        const double r = radii[i];
        bool placed = false;
        for (std::size_t attempt = 0; attempt < attempts_per_sphere && !placed; ++attempt) {
            Vec3 x;
            for (int a = 0; a < (domain.planar ? 2 : 3); ++a)
                x[a] = domain.wrap[a] ? random.uniform(lo[a], hi[a])
                                      : random.uniform(lo[a] + r, hi[a] - r);
            if (!inside_bounds(domain, x, r)) continue;
            // The query cube is padded a little so that round-off in the cell index of a
            // barely overlapping neighbour cannot hide it.
            const bool overlaps = grid.any_near(x, r * (1.0 + 1e-9), [&](std::uint32_t j) {
                const double reach = r + radii[j];
                return norm2(grid.separation(x, centres[j])) < reach * reach;
            });
            if (overlaps) continue;
            grid.insert(static_cast<std::uint32_t>(i), x, r);
            centres.push_back(x);
            placed_volume += body_volume(r, domain.planar);
            placed = true;
        }
        if (!placed) {
            double requested_volume = 0.0;
            for (double rj : radii) requested_volume += body_volume(rj, domain.planar);
            throw InputError(fmt::format(
                "only {} of {} {} fit: {} random positions in a row overlapped, at a solid "
                "fraction of {:.3f} of the region (the full request needs {:.3f}; random "
                "placement rarely exceeds about {}): enlarge the region or lower count or radius",
                centres.size(), radii.size(), domain.planar ? "discs" : "spheres",
                attempts_per_sphere, placed_volume / domain.volume,
                requested_volume / domain.volume, domain.planar ? "0.5" : "0.3"));
        }
    }
    return centres;
}

}  // namespace grainlab::prep
