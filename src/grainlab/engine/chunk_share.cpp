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
        // Not cut: every rank sweeps and kicks everything, the same as one process, and
        // nothing is exchanged (cheaper than sending one rank's results to the others).
        share.count = 0;
        share.first_chunk.assign(share.first_chunk.size(), 0);
        return share;
    }
    // Cuts at equal shares of the work: a chunk's pairs for the sweep and its bodies for the
    // kicks (a body's two half kicks cost about half a listed pair's force,
    // docs/parallel-runs.md), each cut at the chunk bound nearest its share.
    constexpr double body_per_pair = 0.5;
    const auto work_through = [&](std::size_t c) {  // chunks [0, c]
        return static_cast<double>(pairs.chunk_end(c)) +
               body_per_pair * pairs.chunks.first_body[c + 1];
    };
    const double total = work_through(share.count - 1);
    std::size_t c = 0;
    for (int r = 1; r < share.owners; ++r) {
        const double wanted = total * r / share.owners;
        while (c < share.count && work_through(c) <= wanted) ++c;
        // Chunk c holds the share's end: after it if that end is nearer.
        const double before = c > 0 ? work_through(c - 1) : 0.0;
        std::size_t cut = c;
        if (c < share.count && work_through(c) - wanted < wanted - before) cut = c + 1;
        const std::size_t lowest = share.first_chunk[r - 1] + 1;
        const std::size_t highest = share.count - static_cast<std::size_t>(share.owners - r);
        share.first_chunk[r] = std::clamp(std::max(cut, lowest), lowest, highest);
    }
    return share;
}

}  // namespace grainlab::engine
