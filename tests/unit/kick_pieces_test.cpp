// The pieces the half kicks are summed in (engine/kick_pieces.hpp): the fixed chunks cut again
// at the pair list's chunk bounds, every rank's own particles made of whole pieces, the ranks'
// pieces a partition, and a sum whose bits follow the pieces alone.
#include "grainlab/engine/kick_pieces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grainlab/engine/fixed_chunk_sum.hpp"

namespace {

using grainlab::engine::ChunkShare;
using grainlab::engine::kick_pieces;
using grainlab::engine::KickPieces;

// 5,000 particles in 10 list chunks of 500 (the fixed chunks: 1,024 particles each).
std::vector<std::uint32_t> list_bounds() {
    std::vector<std::uint32_t> first_body;
    for (std::uint32_t c = 0; c <= 10; ++c) first_body.push_back(500 * c);
    return first_body;
}

// Rank `rank` of `ranks` owning the chunks [first_chunk[rank], first_chunk[rank + 1]).
ChunkShare share_of(int rank, std::vector<std::size_t> first_chunk) {
    ChunkShare share;
    share.rank = rank;
    share.owners = static_cast<int>(first_chunk.size()) - 1;
    share.count = first_chunk.back();
    share.first_chunk = std::move(first_chunk);
    return share;
}

TEST(KickPieces, FixedChunksCutAgainAtTheListsBounds) {
    const KickPieces one = kick_pieces(5000, list_bounds(), ChunkShare{}, 1);
    EXPECT_FALSE(one.split());
    const std::vector<std::size_t> expected{0,    500,  1000, 1024, 1500, 2000, 2048, 2500,
                                            3000, 3072, 3500, 4000, 4096, 4500, 5000};
    EXPECT_EQ(one.cuts, expected);
    EXPECT_EQ(one.begin(), 0u);
    EXPECT_EQ(one.end(), 5000u);
    // No list chunks (no pairs): the fixed chunks alone, the same on every rank.
    const KickPieces gas = kick_pieces(5000, {}, share_of(1, {0, 0, 0}), 2);
    EXPECT_FALSE(gas.split());
    EXPECT_EQ(gas.cuts, (std::vector<std::size_t>{0, 1024, 2048, 3072, 4096, 5000}));
    EXPECT_EQ(kick_pieces(0, {}, ChunkShare{}, 1).pieces(), 1u);  // one empty piece
}

TEST(KickPieces, EachRankKicksTheBodiesOfItsOwnChunks) {
    const std::vector<std::size_t> cut{0, 3, 7, 10};  // three ranks: 3, 4 and 3 chunks
    std::size_t next = 0;
    for (int r = 0; r < 3; ++r) {
        const KickPieces p = kick_pieces(5000, list_bounds(), share_of(r, cut), 3);
        ASSERT_TRUE(p.split());
        EXPECT_EQ(p.begin(), 500 * cut[r]) << r;
        EXPECT_EQ(p.end(), 500 * cut[r + 1]) << r;
        EXPECT_EQ(p.first(), next) << r;  // the ranks' pieces follow one another
        next = p.last();
        for (int q = 0; q <= 3; ++q) EXPECT_EQ(p.particle_bound(q), 500 * cut[q]);
    }
    EXPECT_EQ(next, kick_pieces(5000, list_bounds(), ChunkShare{}, 1).pieces());
    // A rank that owns no chunk (a list too short for every rank) kicks nothing.
    const KickPieces idle = kick_pieces(5000, list_bounds(), share_of(2, {0, 5, 10, 10}), 3);
    EXPECT_EQ(idle.begin(), idle.end());
}

TEST(KickPieces, TheSumsBitsFollowThePieces) {
    // Terms whose sum depends on where it is cut: 1 after a large value is lost within a
    // piece but kept when it starts one.
    const std::size_t n = 5000;
    std::vector<double> term(n, 1.0);
    for (std::size_t i = 100; i < n; i += 500) term[i] = 1e16;  // inside each list chunk
    const KickPieces pieces = kick_pieces(n, list_bounds(), ChunkShare{}, 1);
    struct Sum {
        double value = 0.0;
        Sum& operator+=(const Sum& o) {
            value += o.value;
            return *this;
        }
    };
    const Sum got =
        grainlab::engine::piece_sum<Sum>(pieces, grainlab::parallel::RankTeam::world(),
                                         [&](std::size_t i, Sum& s) { s.value += term[i]; });
    double expected = 0.0;
    for (std::size_t q = 0; q < pieces.pieces(); ++q) {
        double piece = 0.0;
        for (std::size_t i = pieces.cuts[q]; i < pieces.cuts[q + 1]; ++i) piece += term[i];
        expected += piece;
    }
    EXPECT_EQ(got.value, expected);
    const Sum fixed = grainlab::engine::fixed_chunk_sum<Sum>(
        n, [&](std::size_t i, Sum& s) { s.value += term[i]; });
    EXPECT_NE(got.value, fixed.value);  // the list's cuts do change the bits
}

}  // namespace
