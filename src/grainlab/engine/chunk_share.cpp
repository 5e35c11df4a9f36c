#include "grainlab/engine/chunk_share.hpp"

#include <algorithm>

namespace grainlab::engine {

ChunkShare share_chunks(const neighbor::PairContacts& pairs, int rank, int ranks) {
    ChunkShare share;
    share.rank = rank;
    share.count = pairs.chunks.count();
    // A rank sweeps two chunks beyond its own: with fewer than three chunks each, sweeping
    // would cost more than it splits (and one chunk, a small sample, is swept whole).
    share.owners = std::max(1, std::min(ranks, static_cast<int>(share.count / 3)));
    share.first_chunk.assign(static_cast<std::size_t>(ranks) + 1, share.count);
    share.first_chunk[0] = 0;
    if (share.owners == 1) {
        // Rank 0 sweeps everything; the others own nothing and take its results.
        for (int r = 1; r <= ranks; ++r) share.first_chunk[r] = share.count;
        return share;
    }
    // Cuts at equal shares of the pairs, at least one chunk per owner.
    const double total = static_cast<double>(pairs.size());
    std::size_t c = 0;
    for (int r = 1; r < share.owners; ++r) {
        const double wanted = total * r / share.owners;
        while (c < share.count && static_cast<double>(pairs.chunk_end(c)) <= wanted) ++c;
        const std::size_t lowest = share.first_chunk[r - 1] + 1;
        const std::size_t highest = share.count - static_cast<std::size_t>(share.owners - r);
        c = std::clamp(std::max(c, lowest), lowest, highest);
        share.first_chunk[r] = c;
    }
    return share;
}

}  // namespace grainlab::engine
