// The sweep order of the pair loop's chunks (engine/chunk_sweep.hpp): conflicting chunks in
// colour order, so that every particle receives its contributions in the order of the
// colour phases; nearly storage order; whole colour groups per thread.
#include "grainlab/engine/chunk_sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace {

using grainlab::engine::ChunkSweep;

// Chunks up to two apart (cyclically) write a common particle (neighbor/pair_chunks.hpp).
bool conflict(std::size_t a, std::size_t b, std::size_t count) {
    const std::size_t apart = std::min((a + count - b) % count, (b + count - a) % count);
    return apart != 0 && apart <= 2;
}

// The chunkings the list build makes: 3 to 8 colours, an even number of chunks per colour,
// or three colours over a multiple of three chunks.
struct Chunking {
    std::size_t colours, count;
};
std::vector<Chunking> chunkings() {
    std::vector<Chunking> all;
    for (std::size_t colours = 3; colours <= 8; ++colours)
        for (const std::size_t groups : {2, 4, 5, 6, 16})
            if (colours * groups >= 12) all.push_back({colours, colours * groups});
    return all;
}

TEST(ChunkSweep, ConflictingChunksRunInColourOrderAndEveryChunkOnce) {
    for (const Chunking& k : chunkings()) {
        SCOPED_TRACE(testing::Message() << k.count << " chunks, " << k.colours << " colours");
        ChunkSweep sweep;
        sweep.prepare(k.count, k.colours);
        const std::vector<std::uint32_t>& order = sweep.order();
        ASSERT_EQ(order.size(), k.count);
        std::vector<std::size_t> position(k.count, k.count);
        for (std::size_t p = 0; p < order.size(); ++p) {
            ASSERT_LT(order[p], k.count);
            ASSERT_EQ(position[order[p]], k.count) << "chunk " << order[p] << " twice";
            position[order[p]] = p;
        }
        for (std::size_t a = 0; a < k.count; ++a) {
            std::vector<std::uint32_t> expected;  // the conflicting chunks of lower colour
            for (std::size_t b = 0; b < k.count; ++b) {
                if (!conflict(a, b, k.count)) continue;
                ASSERT_NE(a % k.colours, b % k.colours);  // the colour phases order them
                const bool a_first = a % k.colours < b % k.colours;
                EXPECT_EQ(position[a] < position[b], a_first) << "chunks " << a << ", " << b;
                if (!a_first) expected.push_back(static_cast<std::uint32_t>(b));
            }
            std::vector<std::uint32_t> found(sweep.predecessors_begin(a),
                                             sweep.predecessors_end(a));
            std::sort(found.begin(), found.end());
            EXPECT_EQ(found, expected) << "predecessors of chunk " << a;
        }
    }
}

// Nearly storage order: the cache still holds a chunk's particles, touched as neighbours of
// the chunk before, when the chunk itself runs.
TEST(ChunkSweep, OrderFollowsStorageOrderWithinThreePlaces) {
    ChunkSweep four;
    four.prepare(16, 4);
    const std::vector<std::uint32_t> start(four.order().begin(), four.order().begin() + 10);
    EXPECT_EQ(start, (std::vector<std::uint32_t>{0, 1, 4, 2, 5, 3, 8, 6, 9, 7}));
    for (const Chunking& k : chunkings()) {
        ChunkSweep sweep;
        sweep.prepare(k.count, k.colours);
        for (std::size_t p = 0; p < k.count; ++p)
            EXPECT_LE(std::abs(static_cast<long>(sweep.order()[p]) - static_cast<long>(p)), 3)
                << k.count << " chunks, " << k.colours << " colours, place " << p;
    }
}

// Threads own runs of whole colour groups that cover every chunk once; a run starts with a
// chunk of colour 0, which waits for nothing, so no thread starts by waiting.
TEST(ChunkSweep, ThreadsOwnWholeColourGroupsCoveringEveryChunkOnce) {
    for (const Chunking& k : chunkings())
        for (int threads = 1; threads <= 9; ++threads) {
            SCOPED_TRACE(testing::Message() << k.count << " chunks, " << k.colours << " colours, "
                                            << threads << " threads");
            ChunkSweep sweep;
            sweep.prepare(k.count, k.colours);
            std::size_t expected_first = 0;
            for (int t = 0; t < threads; ++t) {
                std::size_t first = 0, last = 0;
                sweep.owned_run(t, threads, grainlab::engine::ChunkShare{}, first, last);
                EXPECT_EQ(first, expected_first);
                EXPECT_LE(first, last);
                EXPECT_EQ(first % k.colours, 0u);
                if (first < last) {
                    EXPECT_EQ(sweep.predecessors_begin(first), sweep.predecessors_end(first));
                }
                expected_first = last;
            }
            EXPECT_EQ(expected_first, k.count);
        }
}

TEST(ChunkSweep, OneChunkRunsAloneAndACopyStartsEmpty) {
    ChunkSweep sweep;
    sweep.prepare(1, 1);
    ASSERT_EQ(sweep.order(), (std::vector<std::uint32_t>{0}));
    EXPECT_EQ(sweep.predecessors_begin(0), sweep.predecessors_end(0));
    sweep.prepare(24, 3);
    const ChunkSweep copy = sweep;
    EXPECT_EQ(copy.count(), 0u);
    EXPECT_EQ(sweep.count(), 24u);
}

}  // namespace
