#include "grainlab/prep/random_gas.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/random_sequential_addition.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::prep {

std::vector<GasParticle> place_random_gas(const GasRequest& q) {
    if (q.count == 0) return {};
    if (!(q.radius_min > 0.0) || q.radius_max < q.radius_min)
        throw InputError(
            fmt::format("radii must satisfy 0 < radius_min <= radius_max, found {} and {} m",
                        q.radius_min, q.radius_max));
    // Along a periodic axis the gas either spans the whole period (and wraps) or lies inside it.
    std::array<bool, 3> wrap{};
    const Vec3 lo = q.region_min, hi = q.region_max;
    for (int a = 0; a < 3; ++a) {
        if (!q.box || !q.box->periodic[a]) continue;
        const double box_lo = q.box->origin[a], box_hi = q.box->origin[a] + q.box->length[a];
        if (q.region_min[a] < box_lo || q.region_max[a] > box_hi)
            throw InputError(fmt::format(
                "the region [{}, {}] m along {} must lie inside the periodic box [{}, {}] m",
                q.region_min[a], q.region_max[a], "xyz"[a], box_lo, box_hi));
        wrap[a] = q.region_min[a] == box_lo && q.region_max[a] == box_hi;
    }
    AdditionDomain domain;
    domain.lo = lo;
    domain.hi = hi;
    domain.wrap = wrap;
    domain.walls = q.walls;
    domain.planar = q.planar;
    domain.volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (q.planar ? 1.0 : hi[2] - lo[2]);
    require_room_for(domain, 2.0 * q.radius_max);

    RandomStream random(q.seed);
    std::vector<double> radii(q.count);
    for (double& r : radii) r = q.radius_min + (q.radius_max - q.radius_min) * random.uniform();
    // Largest first: big spheres are the hardest to fit once the region fills up.
    std::sort(radii.begin(), radii.end(), std::greater<>());

    const std::vector<Vec3> centres =
        add_spheres_at_random(domain, radii, q.attempts_per_sphere, random);
    std::vector<GasParticle> gas;
    gas.reserve(q.count);
    for (std::size_t i = 0; i < q.count; ++i) gas.push_back({centres[i], radii[i], {}});
    for (auto& p : gas) {
        if (!q.planar) {
            p.velocity = random.direction() * q.speed;
            continue;
        }
        const double angle = 2.0 * std::numbers::pi * random.uniform();  // in the plane
        p.velocity = Vec3{std::cos(angle), std::sin(angle), 0.0} * q.speed;
    }
    return gas;
}

}  // namespace grainlab::prep
