#include "grainlab/engine/particle_removal.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "grainlab/core/errors.hpp"

namespace grainlab::engine {

RemovalPlan plan_removal(const ParticleStore& p, std::span<const ParticleId> ids) {
    RemovalPlan plan;
    plan.removed.assign(p.size(), 0);
    const std::vector<std::size_t> by_id = p.id_order();
    for (const ParticleId id : ids) {
        const auto it = std::lower_bound(by_id.begin(), by_id.end(), id,
                                         [&](std::size_t i, ParticleId v) { return p.id[i] < v; });
        if (it == by_id.end() || p.id[*it] != id)
            throw InputError(fmt::format("cannot remove particle {}: there is no such particle", id));
        if (plan.removed[*it])
            throw InputError(fmt::format("particle {} is listed twice for removal", id));
        plan.removed[*it] = 1;
    }
    plan.new_index.assign(p.size(), RemovalPlan::gone);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!plan.removed[i]) {
            plan.new_index[i] = static_cast<std::uint32_t>(plan.kept.size());
            plan.kept.push_back(i);
        }
    return plan;
}

double removed_kinetic_energy(const ParticleStore& p, const RemovalPlan& plan) {
    double twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (plan.removed[i])
            twice += p.mass[i] * norm2(p.velocity[i]) +
                     p.inertia[i] * norm2(p.angular_velocity[i]);
    return 0.5 * twice;
}

void compact_contacts(neighbor::PairContacts& pairs, const RemovalPlan& plan) {
    std::size_t out = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = plan.new_index[pairs.first[k]], j = plan.new_index[pairs.second[k]];
        if (i == RemovalPlan::gone || j == RemovalPlan::gone) continue;
        pairs.first[out] = i;
        pairs.second[out] = j;
        pairs.image[out] = pairs.image[k];
        pairs.history[out] = pairs.history[k];
        if (pairs.tracking_friction) pairs.friction_total[out] = pairs.friction_total[k];
        ++out;
    }
    pairs.first.resize(out);
    pairs.second.resize(out);
    pairs.image.resize(out);
    pairs.history.resize(out);
    if (pairs.tracking_friction) pairs.friction_total.resize(out);
    // The layer chunks of the old storage order no longer apply; one chunk runs the list
    // serially in its order until the next neighbour build cuts new ones.
    pairs.chunks.colours = 1;
    pairs.chunks.start.clear();
    if (out > 0) pairs.chunks.start = {0, static_cast<std::uint32_t>(out)};
}

void compact_contacts(neighbor::WallContacts& contacts, const RemovalPlan& plan) {
    std::size_t out = 0;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        const std::uint32_t i = plan.new_index[contacts.particle[k]];
        if (i == RemovalPlan::gone) continue;
        contacts.particle[out] = i;
        contacts.wall[out] = contacts.wall[k];
        contacts.feature[out] = contacts.feature[k];
        contacts.history[out] = contacts.history[k];
        ++out;
    }
    contacts.particle.resize(out);
    contacts.wall.resize(out);
    contacts.feature.resize(out);
    contacts.history.resize(out);
}

}  // namespace grainlab::engine
