#pragma once
// How the ranks of a run (parallel/rank_team.hpp) split the pair loop: each owns a run of
// consecutive chunks of the pair list (neighbor/pair_chunks.hpp), slabs of the cell grid,
// cut where the work (pairs and bodies) is balanced, so the cut follows the particles at every list
// build (a settling or a shortening sample moves it).
//
// A pair of chunk c writes the particles of chunks c - 1, c and c + 1; a rank therefore
// sweeps its own chunks and, of the chunk on each side (cyclically), the pairs with a body
// among its own particles, in the global sweep order (engine/chunk_sweep.hpp) restricted to
// them and in list order within a chunk. The particles of its own chunks then receive every
// contribution in the order one process gives them, bit for bit; the others' values on this
// rank are partial, and replaced by their owners' (engine/rank_exchange.hpp). The histories
// of the pairs a rank sweeps beside its own chunks take slots of its own in their blocks'
// pools: that rank's copy of those pools is its scratch until their owner's replaces it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::engine {

// The pairs a rank sweeps in a chunk: all of them in its own chunks; in the chunks beside
// them only those with a body among its own particles [first, first + span), the others' sums
// being the neighbour's to make.
struct SweptPairs {
    std::uint32_t first = 0, span = ~std::uint32_t{0};
    bool keeps(std::uint32_t i, std::uint32_t j) const {
        return i - first < span || j - first < span;
    }
};

struct ChunkShare {
    int rank = 0;
    // The ranks that own chunks (at most one per three chunks; the others own none).
    int owners = 1;
    std::size_t count = 0;  // chunks of the list when cut (owners > 1), else 0
    // Rank r owns chunks [first_chunk[r], first_chunk[r + 1]) (size: ranks + 1).
    std::vector<std::size_t> first_chunk{0, 0};

    // Every chunk is swept here: a single process, or a list too short to split (then every
    // rank sweeps it all).
    bool whole() const { return owners == 1; }
    std::size_t own_begin() const { return first_chunk[rank]; }
    std::size_t own_end() const { return first_chunk[rank + 1]; }

    // The chunks this rank sweeps are those of offset [0, swept()) from sweep_base(),
    // cyclically: its own and one more on each side (all of them for a whole share).
    // A whole share is not cut: its offsets are the chunks' numbers, and it sweeps them all
    // whatever the list (`count` is only set for a cut).
    std::size_t sweep_base() const {
        return whole() || own_begin() == own_end() ? 0 : (own_begin() + count - 1) % count;
    }
    std::size_t swept() const {
        if (own_begin() == own_end()) return 0;
        return std::min(count, own_end() - own_begin() + 2);
    }
    std::size_t offset(std::size_t c) const {
        return whole() ? c : (c + count - sweep_base()) % count;
    }
    bool sweeps(std::size_t c) const { return whole() || offset(c) < swept(); }
    bool owns(std::size_t c) const { return whole() || (c >= own_begin() && c < own_end()); }
    // Which pairs of chunk c this rank sweeps (c one it sweeps; `first_body` the list's).
    SweptPairs swept_pairs(std::size_t c, const std::vector<std::uint32_t>& first_body) const {
        if (owns(c)) return {};
        const std::uint32_t first = first_body[own_begin()];
        return {first, first_body[own_end()] - first};
    }
};

// The share of rank `rank` of `ranks` for the list `pairs` (every rank computes the same
// cuts from the same list).
ChunkShare share_chunks(const neighbor::PairContacts& pairs, int rank, int ranks);

}  // namespace grainlab::engine
