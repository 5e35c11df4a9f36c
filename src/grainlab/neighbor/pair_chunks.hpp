#pragma once
// A partition of the pair list for a parallel force loop whose results do not depend on the
// number of threads.
//
// Particles are stored layer by layer of the cell grid (z-major), and the two bodies of a
// pair lie at most as many layers apart as the pair's search reached (one layer for a
// narrow grading), across the periodic z face included. The chunks are runs of whole layers,
// at least that reach thick, so a pair of chunk c writes only particles of chunks c - 1, c
// and c + 1 (cyclically); chunk c has colour c mod `colours`, with `colours` >= 3 dividing
// the chunk count, so chunks of one colour never write the same particle. The force loop runs
// the colours one after the other, the chunks of a colour in parallel, each chunk in list
// order, and sums each chunk's ledger terms apart; every particle then receives its
// contributions in an order fixed by the partition, which depends on the grid alone.
//
// Each chunk's pairs are cut further into blocks of `block_pairs` consecutive listed pairs
// (the chunk's last block shorter), each with its own history pool (history_pool.hpp): a
// chunk may list millions of pairs (a layer of a large packing), a 16-bit slot indexes at
// most 65,535. A block never crosses a chunk's end, so its pool is taken from and freed by
// the one thread that sweeps the chunk, in list order, as a whole chunk's pool would be: the
// histories are the same for any block size, only where they are kept differs.
#include <cstdint>
#include <vector>

#include "grainlab/neighbor/history_pool.hpp"

namespace grainlab::neighbor {

struct PairChunks {
    static constexpr std::uint32_t max_block_pairs = HistoryPool::max_slots;

    std::size_t colours = 1;
    // Chunk c holds the rows (the pairs listed by first body) of the bodies
    // [first_body[c], first_body[c + 1]); empty when there are no pairs.
    std::vector<std::uint32_t> first_body;
    // Chunk c's pairs form the blocks [first_block[c], first_block[c + 1]), of block_pairs
    // pairs each but the last (a chunk without pairs has none); empty with first_body.
    std::uint32_t block_pairs = max_block_pairs;
    std::vector<std::uint32_t> first_block;

    std::size_t count() const { return first_body.empty() ? 0 : first_body.size() - 1; }
    std::size_t blocks() const { return first_block.empty() ? 0 : first_block.back(); }
    std::size_t bytes() const {
        return (first_body.capacity() + first_block.capacity()) * sizeof(std::uint32_t);
    }
};

}  // namespace grainlab::neighbor
