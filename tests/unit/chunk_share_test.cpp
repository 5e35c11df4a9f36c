// The ranks' split of the pair loop (engine/chunk_share.hpp): every chunk owned by exactly one
// rank, the cuts at equal shares of the pairs, each rank sweeping its own chunks and the two
// beside them (cyclically), of those only the pairs that reach its own particles, and a list
// too short for every rank swept by fewer.
#include "grainlab/engine/chunk_share.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace {

using grainlab::engine::ChunkShare;
using grainlab::engine::share_chunks;

// A list of `pairs_per_chunk.size()` chunks of 10 bodies each, chunk c's pairs all in the row
// of its first body.
grainlab::neighbor::PairContacts list_of(const std::vector<std::uint32_t>& pairs_per_chunk) {
    grainlab::neighbor::PairContacts pairs;
    const std::uint32_t count = static_cast<std::uint32_t>(pairs_per_chunk.size());
    pairs.chunks.colours = count > 1 ? 3 : 1;
    for (std::uint32_t c = 0; c <= count; ++c) pairs.chunks.first_body.push_back(10 * c);
    pairs.row_start.assign(10 * count + 1, 0);
    std::uint32_t total = 0;
    for (std::uint32_t i = 0; i < 10 * count; ++i) {
        if (i % 10 == 0) total += pairs_per_chunk[i / 10];
        pairs.row_start[i + 1] = total;
    }
    pairs.partner.assign(total, 0);
    return pairs;
}

TEST(ChunkShare, EveryChunkHasOneOwnerWhateverTheRanks) {
    const auto pairs = list_of(std::vector<std::uint32_t>(24, 50));
    for (int ranks = 1; ranks <= 9; ++ranks) {
        std::vector<int> owners(24, 0);
        for (int r = 0; r < ranks; ++r) {
            const ChunkShare share = share_chunks(pairs, r, ranks);
            for (std::size_t c = 0; c < 24; ++c) owners[c] += share.owns(c);
        }
        for (int c = 0; c < 24; ++c) EXPECT_EQ(owners[c], 1) << ranks << " ranks, chunk " << c;
    }
}

TEST(ChunkShare, TwoRanksSweepTheirHalvesAndTheChunksBeside) {
    const auto pairs = list_of(std::vector<std::uint32_t>(12, 50));
    const ChunkShare first = share_chunks(pairs, 0, 2), second = share_chunks(pairs, 1, 2);
    EXPECT_EQ(first.owners, 2);
    EXPECT_EQ(first.own_end(), 6u);  // equal pairs per chunk: the halves
    EXPECT_EQ(second.own_begin(), 6u);
    for (std::size_t c = 0; c < 12; ++c) {
        EXPECT_EQ(first.sweeps(c), c <= 6 || c == 11) << c;  // wraps to the last chunk
        EXPECT_EQ(second.sweeps(c), c >= 5 || c == 0) << c;
    }
    // Beside its own chunks, only the pairs with a body among its own particles [0, 60).
    const auto beside = first.swept_pairs(6, pairs.chunks.first_body);
    EXPECT_TRUE(beside.keeps(61, 59));
    EXPECT_FALSE(beside.keeps(61, 65));
    const auto own = first.swept_pairs(3, pairs.chunks.first_body);
    EXPECT_TRUE(own.keeps(31, 45));
}

TEST(ChunkShare, CutsFollowThePairsAndBodies) {
    // The first three chunks hold as much work, pairs and half their bodies (3 x (40 + 5)), as
    // the nine others (9 x (10 + 5)): the cut after them.
    std::vector<std::uint32_t> counts(12, 10);
    counts[0] = counts[1] = counts[2] = 40;
    EXPECT_EQ(share_chunks(list_of(counts), 0, 2).own_end(), 3u);
    // Ten equal chunks on three ranks: shares end at 3.33 and 6.67 chunks, cut at the nearest
    // bounds.
    const auto equal = list_of(std::vector<std::uint32_t>(10, 20));
    EXPECT_EQ(share_chunks(equal, 1, 3).own_begin(), 3u);
    EXPECT_EQ(share_chunks(equal, 2, 3).own_begin(), 7u);
}

TEST(ChunkShare, AShortListIsSweptByFewerRanks) {
    const auto pairs = list_of(std::vector<std::uint32_t>(9, 5));
    const ChunkShare last = share_chunks(pairs, 3, 4);
    EXPECT_EQ(last.owners, 3);  // at least three chunks a rank
    EXPECT_EQ(last.own_begin(), last.own_end());
    for (std::size_t c = 0; c < 9; ++c) EXPECT_FALSE(last.sweeps(c));
    const auto one = list_of({40});  // a small sample: a single chunk
    // Not cut: every rank sweeps it whole (nothing to exchange).
    for (int r = 0; r < 2; ++r) {
        const ChunkShare share = share_chunks(one, r, 2);
        EXPECT_TRUE(share.whole());
        EXPECT_TRUE(share.sweeps(0));
        EXPECT_EQ(share.count, 0u);
    }
}

TEST(ChunkShare, OneProcessSweepsEverything) {
    const ChunkShare alone;  // not cut
    EXPECT_TRUE(alone.whole());
    for (std::size_t c = 0; c < 30; ++c) {
        EXPECT_TRUE(alone.sweeps(c));
        EXPECT_TRUE(alone.owns(c));
    }
}

}  // namespace
