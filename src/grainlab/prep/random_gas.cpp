#include "grainlab/prep/random_gas.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/random_stream.hpp"
#include "grainlab/prep/sphere_grid.hpp"

namespace grainlab::prep {
namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

}  // namespace

std::vector<GasParticle> place_random_gas(const GasRequest& q) {
    if (q.count == 0) return {};
    if (!(q.radius_min > 0.0) || q.radius_max < q.radius_min)
        throw InputError(
            fmt::format("radii must satisfy 0 < radius_min <= radius_max, found {} and {} m",
                        q.radius_min, q.radius_max));
    // Along a periodic axis the gas either spans the whole period (and wraps) or lies inside it.
    std::array<bool, 3> wrap{};
    Vec3 lo = q.region_min, hi = q.region_max;
    for (int a = 0; a < 3; ++a) {
        if (!q.box || !q.box->periodic[a]) continue;
        const double box_lo = q.box->origin[a], box_hi = q.box->origin[a] + q.box->length[a];
        if (q.region_min[a] < box_lo || q.region_max[a] > box_hi)
            throw InputError(fmt::format(
                "the region [{}, {}] m along {} must lie inside the periodic box [{}, {}] m",
                q.region_min[a], q.region_max[a], "xyz"[a], box_lo, box_hi));
        wrap[a] = q.region_min[a] == box_lo && q.region_max[a] == box_hi;
    }
    for (int a = 0; a < 3; ++a)
        if (!wrap[a] && hi[a] - lo[a] < 2.0 * q.radius_max)
            throw InputError(fmt::format(
                "the region is {} m wide along {}, narrower than the largest diameter {} m",
                hi[a] - lo[a], "xyz"[a], 2.0 * q.radius_max));

    RandomStream random(q.seed);
    std::vector<double> radii(q.count);
    for (double& r : radii) r = q.radius_min + (q.radius_max - q.radius_min) * random.uniform();
    // Largest first: big spheres are the hardest to fit once the region fills up.
    std::sort(radii.begin(), radii.end(), std::greater<>());

    double region_volume = 1.0;
    for (int a = 0; a < 3; ++a) region_volume *= hi[a] - lo[a];
    double requested_volume = 0.0;
    for (double r : radii) requested_volume += sphere_volume(r);

    SphereGrid grid(lo, hi, wrap, 2.0 * q.radius_max, 4 * q.count + 64);
    std::vector<GasParticle> gas;
    gas.reserve(q.count);
    double placed_volume = 0.0;
    for (std::size_t i = 0; i < q.count; ++i) {
        const double r = radii[i];
        bool placed = false;
        for (std::size_t attempt = 0; attempt < q.attempts_per_sphere && !placed; ++attempt) {
            Vec3 x;
            for (int a = 0; a < 3; ++a)
                x[a] =
                    wrap[a] ? random.uniform(lo[a], hi[a]) : random.uniform(lo[a] + r, hi[a] - r);
            bool free = true;
            for (const auto& w : q.walls) free = free && w.distance(x) >= r;
            if (!free) continue;
            grid.for_each_near(x, [&](std::uint32_t j) {
                const double reach = r + gas[j].radius;
                if (free && norm2(grid.separation(x, gas[j].position)) < reach * reach)
                    free = false;
            });
            if (!free) continue;
            grid.insert(static_cast<std::uint32_t>(gas.size()), x);
            gas.push_back({x, r, {}});
            placed_volume += sphere_volume(r);
            placed = true;
        }
        if (!placed)
            throw InputError(fmt::format(
                "only {} of {} spheres fit: {} random positions in a row overlapped, at a solid "
                "fraction of {:.3f} of the region (the full request needs {:.3f}; random "
                "placement rarely exceeds about 0.3): enlarge the region or lower count or radius",
                gas.size(), q.count, q.attempts_per_sphere, placed_volume / region_volume,
                requested_volume / region_volume));
    }
    for (auto& p : gas) p.velocity = random.direction() * q.speed;
    return gas;
}

}  // namespace grainlab::prep
