#include "grainlab/neighbor/pair_history_carry.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <type_traits>
#include <utility>

namespace grainlab::neighbor {
namespace {

bool has_history(const contact::ContactHistory& h) {
    return h.tangential_force != Vec3{} || h.tangential_strain_energy != 0.0;
}

}  // namespace

void PairHistoryCarry::save(const ParticleStore& particles, const PairContacts& pairs) {
    const ParticleId max_id =
        particles.size() ? *std::max_element(particles.id.begin(), particles.id.end()) : 0;
    start_.assign(static_cast<std::size_t>(max_id) + 2, 0);
    pairs.for_each_pair([&](std::uint32_t i, std::size_t k, const contact::ContactHistory& h) {
        if (has_history(h))
            ++start_[std::min(particles.id[i], particles.id[pairs.second(k)]) + std::size_t{1}];
    });
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    const std::size_t saved = start_.back();
    higher_.resize(saved);
    history_.resize(saved);
    first_is_lower_.resize(saved);
    friction_total_.resize(pairs.tracking_friction ? saved : 0);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    pairs.for_each_pair([&](std::uint32_t i, std::size_t k, const contact::ContactHistory& h) {
        if (!has_history(h)) return;
        const ParticleId a = particles.id[i], b = particles.id[pairs.second(k)];
        const std::uint32_t at = fill[std::min(a, b)]++;
        higher_[at] = std::max(a, b);
        history_[at] = h;
        first_is_lower_[at] = a < b;
        if (pairs.tracking_friction) friction_total_[at] = pairs.friction_total[k];
    });
    // Each row ascending by the higher id, for a bisection: a large sphere of a wide grading
    // touches hundreds of others.
    std::vector<std::uint32_t> order(saved);
    std::iota(order.begin(), order.end(), 0u);
    for (std::size_t row = 0; row + 1 < start_.size(); ++row)
        std::sort(order.begin() + start_[row], order.begin() + start_[row + 1],
                  [&](std::uint32_t a, std::uint32_t b) { return higher_[a] < higher_[b]; });
    const auto permute = [&](auto& values) {
        if (values.empty()) return;
        std::remove_reference_t<decltype(values)> sorted(values.size());
        for (std::size_t s = 0; s < saved; ++s) sorted[s] = values[order[s]];
        values = std::move(sorted);
    };
    permute(higher_);
    permute(history_);
    permute(first_is_lower_);
    permute(friction_total_);
}

std::uint32_t PairHistoryCarry::find(ParticleId a, ParticleId b) const {
    const ParticleId lower = std::min(a, b), higher = std::max(a, b);
    if (std::size_t{lower} + 1 >= start_.size()) return not_saved;
    const auto row_end = higher_.begin() + start_[lower + 1];
    const auto at = std::lower_bound(higher_.begin() + start_[lower], row_end, higher);
    return at != row_end && *at == higher ? static_cast<std::uint32_t>(at - higher_.begin())
                                          : not_saved;
}

void PairHistoryCarry::carry(const ParticleStore& particles,
                             const std::optional<boundary::PeriodicBox>& box, PairContacts& pairs,
                             const std::function<bool(std::size_t)>& carries) {
    if (pairs.tracking_friction) pairs.friction_total.assign(pairs.size(), 0.0);
    const auto shifts = box ? box->shift_table() : std::array<Vec3, 27>{};
    const std::ptrdiff_t chunks = static_cast<std::ptrdiff_t>(pairs.chunks.count());
    // Each chunk writes its own pairs' slots and its own blocks' pools alone.
#pragma omp parallel for schedule(dynamic) if (pairs.size() > 16384)
    for (std::ptrdiff_t chunk = 0; chunk < chunks; ++chunk) {
        const std::size_t c = static_cast<std::size_t>(chunk);
        if (!carries(c)) continue;
        const std::size_t begin = pairs.chunk_begin(c), end = pairs.chunk_end(c);
        const std::uint32_t first_body = pairs.chunks.first_body[c],
                            last_body = pairs.chunks.first_body[c + 1];
        std::vector<std::uint32_t> carried(end - begin, not_saved);
        std::vector<std::size_t> contacts(
            pairs.chunks.first_block[c + 1] - pairs.chunks.first_block[c], 0);
        for (std::uint32_t i = first_body; i < last_body; ++i)
            for (std::size_t k = pairs.row_start[i]; k < pairs.row_start[i + 1]; ++k) {
                const std::uint32_t j = pairs.second(k);
                carried[k - begin] = find(particles.id[i], particles.id[j]);
                const Vec3 d =
                    particles.position[j] + shifts[pairs.image(k)] - particles.position[i];
                const double reach = particles.radius[i] + particles.radius[j];
                if (carried[k - begin] != not_saved || norm2(d) < reach * reach)
                    ++contacts[(k - begin) / pairs.chunks.block_pairs];
            }
        for (std::size_t b = 0; b < contacts.size(); ++b)
            pairs.history_pools[pairs.chunks.first_block[c] + b].reset(contacts[b]);
        auto pools = pairs.block_pools(c);
        for (std::uint32_t i = first_body; i < last_body; ++i)
            for (std::size_t k = pairs.row_start[i]; k < pairs.row_start[i + 1]; ++k) {
                HistoryPool& pool = pools.at(k);
                const std::uint32_t saved = carried[k - begin];
                if (saved == not_saved) continue;
                contact::ContactHistory h = history_[saved];
                const bool first_is_lower = particles.id[i] < particles.id[pairs.second(k)];
                if ((first_is_lower_[saved] != 0) != first_is_lower)
                    h.tangential_force = -h.tangential_force;
                pairs.history_slot[k] = pool.take();
                pool[pairs.history_slot[k]] = h;
                if (pairs.tracking_friction) pairs.friction_total[k] = friction_total_[saved];
            }
    }
    *this = PairHistoryCarry{};
}

}  // namespace grainlab::neighbor
