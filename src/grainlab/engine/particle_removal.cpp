#include "grainlab/engine/particle_removal.hpp"

#include <fmt/format.h>

#include <algorithm>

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
            throw InputError(
                fmt::format("cannot remove particle {}: there is no such particle", id));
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
            twice += p.mass(i) * norm2(p.velocity[i]) + p.inertia(i) * norm2(p.angular_velocity[i]);
    return 0.5 * twice;
}

void compact_contacts(neighbor::PairContacts& pairs, const RemovalPlan& plan) {
    // The kept particles keep their relative order (plan.kept ascends), so the rows stay
    // ordered by first body and each pair keeps its lower index first.
    std::vector<std::uint32_t> row_start(plan.kept.size() + 1, 0);
    // The layer chunks of the old storage order no longer apply; one chunk, with one history
    // pool, runs the list serially in its order until the next neighbour build cuts new ones.
    std::size_t contacts = 0;
    for (const std::uint32_t slot : pairs.history_slot)
        contacts += slot != neighbor::PairContacts::no_slot;
    neighbor::HistoryPool pool;
    pool.reset(contacts);
    std::size_t out = 0;
    for (std::size_t c = 0; c < pairs.chunks.count(); ++c) {
        const neighbor::HistoryPool& old_pool = pairs.history_pools[c];
        for (std::uint32_t old_i = pairs.chunks.first_body[c];
             old_i < pairs.chunks.first_body[c + 1]; ++old_i) {
            const std::uint32_t i = plan.new_index[old_i];
            for (std::size_t k = pairs.row_start[old_i]; k < pairs.row_start[old_i + 1]; ++k) {
                const std::uint32_t j = plan.new_index[pairs.second(k)];
                if (i == RemovalPlan::gone || j == RemovalPlan::gone) continue;
                pairs.partner[out] = neighbor::pack_partner(j, pairs.image(k));
                std::uint32_t slot = neighbor::PairContacts::no_slot;
                if (pairs.history_slot[k] != neighbor::PairContacts::no_slot) {
                    slot = pool.take();
                    pool[slot] = old_pool[pairs.history_slot[k]];
                }
                pairs.history_slot[out] = slot;
                if (pairs.tracking_friction) pairs.friction_total[out] = pairs.friction_total[k];
                ++out;
                ++row_start[i + 1];
            }
        }
    }
    for (std::size_t i = 0; i < plan.kept.size(); ++i) row_start[i + 1] += row_start[i];
    pairs.row_start = std::move(row_start);
    pairs.partner.resize(out);
    pairs.history_slot.resize(out);
    if (pairs.tracking_friction) pairs.friction_total.resize(out);
    pairs.chunks.colours = 1;
    pairs.chunks.first_body.clear();
    pairs.history_pools.clear();
    if (out > 0) {
        pairs.chunks.first_body = {0, static_cast<std::uint32_t>(plan.kept.size())};
        pairs.history_pools.push_back(std::move(pool));
    }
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
