#pragma once
// A partition of the pair list for a parallel force loop whose results do not depend on the
// number of threads.
//
// Particles are stored layer by layer of the cell grid (z-major), and a pair (i, j) is listed
// with j > i, so the second body of a pair lies in the layer of the first or in the next
// one, or, across a periodic z face, in the last layer when the first is in layer 0. The
// chunks are runs of whole layers, in a number that is a multiple of three: a pair of chunk
// c then writes only particles of chunks c and c + 1 (and the last chunk for c = 0), and
// chunks of one colour (c mod 3) never write the same particle. The force loop runs the three
// colours one after the other, the chunks of a colour in parallel, each chunk in list order,
// and sums each chunk's ledger terms apart; every particle then receives its contributions
// in an order fixed by the partition, which depends on the grid alone.
#include <cstdint>
#include <vector>

namespace grainlab::neighbor {

struct PairChunks {
    static constexpr std::size_t colours = 3;
    // Pairs of chunk c are [start[c], start[c + 1]); empty when there are no pairs.
    std::vector<std::uint32_t> start;

    std::size_t count() const { return start.empty() ? 0 : start.size() - 1; }
    std::size_t bytes() const { return start.capacity() * sizeof(std::uint32_t); }
};

}  // namespace grainlab::neighbor
