#include "grainlab/prep/particle_selection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::prep {

std::size_t selection_count(std::size_t particles, double fraction) {
    if (!(fraction >= 0.0 && fraction <= 1.0))
        throw InputError(
            fmt::format("the fraction of particles must be in [0, 1], found {}", fraction));
    return std::min(particles,
                    static_cast<std::size_t>(std::llround(fraction * double(particles))));
}

namespace {

void check_count(const ParticleStore& p, std::size_t count) {
    if (count > p.size())
        throw InputError(fmt::format("cannot remove {} particles: the sample has {}", count,
                                     p.size()));
}

}  // namespace

std::vector<ParticleId> random_particle_ids(const ParticleStore& p, std::size_t count,
                                            std::uint64_t seed) {
    check_count(p, count);
    std::vector<ParticleId> ids = p.id;
    std::sort(ids.begin(), ids.end());
    RandomStream random(seed);
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t left = ids.size() - k;
        const auto pick =
            std::min(left - 1, static_cast<std::size_t>(random.uniform() * double(left)));
        std::swap(ids[k], ids[k + pick]);
    }
    ids.resize(count);
    return ids;
}

std::vector<ParticleId> smallest_particle_ids(const ParticleStore& p, std::size_t count) {
    check_count(p, count);
    std::vector<std::size_t> order(p.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    // By size: the radius, for ellipses the area's a b.
    const auto size = [&](std::size_t i) {
        return p.ellipses() ? p.radius[i] * p.semi_minor[i] : p.radius[i];
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::pair(size(a), p.id[a]) < std::pair(size(b), p.id[b]);
    });
    std::vector<ParticleId> ids;
    for (std::size_t k = 0; k < count; ++k) ids.push_back(p.id[order[k]]);
    return ids;
}

std::vector<ParticleId> particle_ids_outside(const ParticleStore& p, const Vec3& lo,
                                             const Vec3& hi) {
    const int axes = p.discs ? 2 : 3;
    std::vector<ParticleId> ids;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (int a = 0; a < axes; ++a)
            if (!(p.position[i][a] >= lo[a] && p.position[i][a] <= hi[a])) {
                ids.push_back(p.id[i]);
                break;
            }
    std::sort(ids.begin(), ids.end());
    return ids;
}

}  // namespace grainlab::prep
