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
    // The histories of the kept pairs that hold a slot, in list order, while the pools are
    // cut anew.
    std::vector<contact::ContactHistory> kept_history;
    constexpr neighbor::PairContacts::Slot holds = 0;  // a kept pair with a history, for now
    std::size_t out = 0;
    pairs.for_each_pair_pool([&](std::uint32_t old_i, std::size_t k,
                                 const neighbor::HistoryPool& old_pool) {
        const std::uint32_t i = plan.new_index[old_i];
        const std::uint32_t j = plan.new_index[pairs.second(k)];
        if (i == RemovalPlan::gone || j == RemovalPlan::gone) return;
        pairs.partner[out] = neighbor::pack_partner(j, pairs.image(k));
        neighbor::PairContacts::Slot slot = neighbor::PairContacts::no_slot;
        if (pairs.history_slot[k] != neighbor::PairContacts::no_slot) {
            kept_history.push_back(old_pool[pairs.history_slot[k]]);
            slot = holds;
        }
        pairs.history_slot[out] = slot;
        if (pairs.tracking_friction) pairs.friction_total[out] = pairs.friction_total[k];
        ++out;
        ++row_start[i + 1];
    });
    for (std::size_t i = 0; i < plan.kept.size(); ++i) row_start[i + 1] += row_start[i];
    pairs.row_start = std::move(row_start);
    pairs.partner.resize(out);
    pairs.history_slot.resize(out);
    if (pairs.tracking_friction) pairs.friction_total.resize(out);
    // The layer chunks of the old storage order no longer apply; one chunk runs the list
    // serially in its order until the next neighbour build cuts new ones. Its blocks are as
    // long as the old ones, their pools sized for the kept histories and filled in list order.
    pairs.chunks.colours = 1;
    pairs.chunks.first_body.clear();
    if (out > 0) pairs.chunks.first_body = {0, static_cast<std::uint32_t>(plan.kept.size())};
    pairs.cut_blocks(pairs.chunks.block_pairs);
    std::vector<std::size_t> contacts(pairs.chunks.blocks(), 0);
    for (std::size_t k = 0; k < out; ++k)
        contacts[k / pairs.chunks.block_pairs] +=
            pairs.history_slot[k] != neighbor::PairContacts::no_slot;
    for (std::size_t b = 0; b < contacts.size(); ++b) pairs.history_pools[b].reset(contacts[b]);
    std::size_t next = 0;
    pairs.for_each_pair_pool([&](std::uint32_t, std::size_t k, neighbor::HistoryPool& pool) {
        if (pairs.history_slot[k] == neighbor::PairContacts::no_slot) return;
        pairs.history_slot[k] = pool.take();
        pool[pairs.history_slot[k]] = kept_history[next++];
    });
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
