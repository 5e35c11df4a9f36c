// The consistency rules of the contact lists (contact_list_checks.hpp), as the neighbour
// build makes them (neighbor_search.cpp) and the force loop relies on them.
#include "grainlab/neighbor/contact_list_checks.hpp"

#include <tuple>

#include <fmt/format.h>

#include <algorithm>

namespace grainlab::neighbor {
namespace {

// A list of boundaries: starts at 0, never decreases, ends at `last`.
bool is_partition(const std::vector<std::uint32_t>& bounds, std::size_t last) {
    return !bounds.empty() && bounds.front() == 0 && bounds.back() == last &&
           std::is_sorted(bounds.begin(), bounds.end());
}

std::optional<std::string> row_inconsistency(const PairContacts& pairs, std::size_t particles,
                                             bool periodic) {
    if (pairs.row_start.empty()) {
        if (pairs.size() != 0) return fmt::format("{} pairs listed without rows", pairs.size());
        return std::nullopt;
    }
    if (pairs.row_start.size() != particles + 1)
        return fmt::format("{} rows of pairs for {} particles", pairs.rows(), particles);
    if (!is_partition(pairs.row_start, pairs.size()))
        return "rows of pairs out of order or not ending at the last pair";
    if (pairs.history_slot.size() != pairs.size())
        return fmt::format("{} history slots for {} pairs", pairs.history_slot.size(),
                           pairs.size());
    const std::size_t friction = pairs.friction_total.size();
    if (friction != 0 ? friction != pairs.size() : pairs.tracking_friction && pairs.size() != 0)
        return fmt::format("{} friction totals for {} pairs", friction, pairs.size());
    for (const std::uint32_t packed : pairs.partner) {
        if (partner_index(packed) >= particles)
            return fmt::format("a pair with particle {} of {}", partner_index(packed), particles);
        const boundary::ImageCode image = partner_image(packed);
        if (image >= 27 || (!periodic && image != boundary::no_image))
            return fmt::format("a pair with periodic image code {}{}", image,
                               periodic ? "" : " without a periodic box");
    }
    return std::nullopt;
}

// Chunks of whole rows covering every pair, of a colour count the sweep can order, each pair
// joining the same or neighbouring chunks (so no two threads write one particle).
std::optional<std::string> chunk_inconsistency(const PairContacts& pairs) {
    const PairChunks& chunks = pairs.chunks;
    if (chunks.first_body.empty()) {
        if (pairs.size() != 0 || !chunks.first_block.empty() || !pairs.history_pools.empty())
            return "pairs, blocks or pools without chunks";
        return std::nullopt;
    }
    const std::size_t count = chunks.count();
    if (count == 0 || !is_partition(chunks.first_body, pairs.rows()))
        return "chunks out of order or not covering every row";
    if (chunks.colours < 1 || chunks.colours > count || (count > 1 && count % chunks.colours))
        return fmt::format("{} chunks of {} colours", count, chunks.colours);
    if (count > 1) {
        std::vector<std::uint32_t> chunk_of(pairs.rows());
        for (std::size_t c = 0; c < count; ++c)
            std::fill(chunk_of.begin() + chunks.first_body[c],
                      chunk_of.begin() + chunks.first_body[c + 1], static_cast<std::uint32_t>(c));
        for (std::uint32_t i = 0; i < pairs.rows(); ++i)
            for (std::size_t k = pairs.row_start[i]; k < pairs.row_start[i + 1]; ++k) {
                const std::size_t a = chunk_of[i], b = chunk_of[pairs.second(k)];
                if (std::min((a + count - b) % count, (b + count - a) % count) > 1)
                    return "a pair joining chunks that are not neighbours";
            }
    }
    if (chunks.block_pairs < 1 || chunks.block_pairs > PairChunks::max_block_pairs)
        return fmt::format("blocks of {} pairs", chunks.block_pairs);
    if (chunks.first_block.size() != chunks.first_body.size() || chunks.first_block.front() != 0)
        return "blocks that do not match the chunks";
    for (std::size_t c = 0; c < count; ++c) {
        const std::size_t listed = pairs.chunk_end(c) - pairs.chunk_begin(c);
        const std::size_t needed = (listed + chunks.block_pairs - 1) / chunks.block_pairs;
        if (chunks.first_block[c + 1] < chunks.first_block[c] ||
            chunks.first_block[c + 1] - chunks.first_block[c] != needed)
            return fmt::format("chunk {} with {} pairs in {} blocks of {}", c, listed,
                               static_cast<long long>(chunks.first_block[c + 1]) -
                                   chunks.first_block[c],
                               chunks.block_pairs);
    }
    if (chunks.blocks() != pairs.history_pools.size())
        return fmt::format("{} blocks with {} history pools", chunks.blocks(),
                           pairs.history_pools.size());
    return std::nullopt;
}

}  // namespace

std::optional<std::string> pair_list_inconsistency(const PairContacts& pairs,
                                                   std::size_t particles, bool periodic) {
    if (auto rows = row_inconsistency(pairs, particles, periodic)) return rows;
    if (auto chunks = chunk_inconsistency(pairs)) return chunks;
    std::optional<std::string> slot;
    pairs.for_each_pair_pool([&](std::uint32_t, std::size_t k, const HistoryPool& pool) {
        const auto s = pairs.history_slot[k];
        if (!slot && s != PairContacts::no_slot && s >= pool.size())
            slot = fmt::format("pair {} in history slot {} of a pool of {}", k, s, pool.size());
    });
    return slot;
}

std::optional<std::string> wall_list_inconsistency(
    const WallContacts& contacts, std::size_t particles, std::size_t walls,
    const std::function<std::size_t(std::size_t)>& features_of) {
    const std::size_t n = contacts.size();
    if (contacts.wall.size() != n || contacts.feature.size() != n || contacts.history.size() != n)
        return "wall candidate arrays of different lengths";
    for (std::size_t k = 0; k < n; ++k) {
        if (contacts.particle[k] >= particles)
            return fmt::format("a wall candidate with particle {} of {}", contacts.particle[k],
                               particles);
        if (contacts.wall[k] >= walls)
            return fmt::format("a candidate of wall {} of {}", contacts.wall[k], walls);
        if (contacts.feature[k] >= features_of(contacts.wall[k]))
            return fmt::format("a candidate of feature {} of a wall of {}", contacts.feature[k],
                               features_of(contacts.wall[k]));
        // The list build's order, which the force loop's chunks and feature runs read.
        const auto key = [&](std::size_t c) {
            return std::tuple(contacts.wall[c], contacts.particle[c], contacts.feature[c]);
        };
        if (k > 0 && !(key(k - 1) < key(k)))
            return fmt::format("wall candidates out of order at {} (by wall, particle, feature)",
                               k);
    }
    return std::nullopt;
}

}  // namespace grainlab::neighbor
