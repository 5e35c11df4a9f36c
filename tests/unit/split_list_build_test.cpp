// A list build split into parts (the ranks of a run, each searching a run of the cell grid,
// and the threads within one) must give the list of one search, bit for bit: the same rows,
// partners and image codes, and the same histories in the same slots of the same pools. And a
// build that carries the histories of some chunks only (a rank carries those it sweeps) must
// give those chunks exactly what a whole build gives them, and the others no history at all.
//
// Two clouds: a narrow grading in a periodic cell (every search one cell wide, the pairs
// found in row order) and a wide one (size ratio 20) in an open box, whose large particles'
// searches find pairs out of row order, so the parts' pairs are sorted into rows after the
// join.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/engine/threads.hpp"
#include "grainlab/neighbor/contact_lists.hpp"
#include "grainlab/neighbor/neighbor_search.hpp"
#include "support/property_fixtures.hpp"

namespace grainlab::neighbor {
namespace {

struct Sample {
    ParticleStore particles;
    std::optional<boundary::PeriodicBox> box;
    double skin = 0.0;
};

// `count` spheres of radii log-uniform over `size_ratio` in a cube filled to about 0.55.
Sample random_sample(std::size_t count, double size_ratio, bool periodic, std::uint64_t seed) {
    testing::Random rng(seed);
    const double r_min = 1e-3;
    std::vector<double> radii(count);
    double volume = 0.0;
    for (double& r : radii) {
        r = r_min * std::pow(size_ratio, rng.uniform());
        volume += 4.18879 * r * r * r;
    }
    Sample s;
    s.skin = 0.5 * r_min;
    const double side = std::cbrt(volume / 0.55);
    if (periodic) s.box = boundary::PeriodicBox{{0, 0, 0}, {side, side, side}, {true, true, true}};
    for (const double r : radii)
        s.particles.add_sphere(
            {rng.uniform(0.0, side), rng.uniform(0.0, side), rng.uniform(0.0, side)}, r, 2650.0, 0);
    return s;
}

// Gives every touching pair with an even id sum a history that names it, builds again after
// the particles moved by a fraction of the skin (the next build sorts them anew).
void give_histories_and_move(Sample& s, PairContacts& pairs, std::uint64_t seed) {
    const ParticleStore& p = s.particles;
    pairs.tracking_friction = true;
    pairs.friction_total.assign(pairs.size(), 0.0);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const ParticleId a = p.id[pairs.first(k)], b = p.id[pairs.second(k)];
        if ((a + b) % 2) continue;
        pairs.set_history(k, {{a + 1.0, -(b + 1.0), 0.5 * a}, 1.0 + a + 0.25 * b});
        pairs.friction_total[k] = 3.0 + a + b;
    }
    testing::Random rng(seed);
    for (Vec3& x : s.particles.position)
        x += Vec3{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)} *
             (0.3 * s.skin);
}

// The build of `s` in `parts` parts joined in part order, carrying the chunks `carries` says.
template <class Carries>
void split_build(NeighborSearch& search, Sample& s, PairContacts& pairs, std::size_t parts,
                 Carries carries) {
    search.begin_build(s.particles, s.box, pairs);
    std::vector<std::uint32_t> found;
    for (std::size_t part = 0; part < parts; ++part) {
        const std::vector<std::uint32_t> mine = search.search_part(s.particles, s.box, part, parts);
        found.insert(found.end(), mine.begin(), mine.end());
    }
    search.list_pairs(s.particles, found, pairs);
    search.carry_histories(s.particles, s.box, pairs, carries);
}

// Two builds of the same sample: the whole one and a split one, from the same first list.
struct TwoBuilds {
    Sample whole, split;
    PairContacts whole_pairs, split_pairs;
};

template <class Carries>
TwoBuilds build_both(std::size_t count, double size_ratio, bool periodic, std::size_t parts,
                     Carries carries) {
    TwoBuilds b;
    b.whole = random_sample(count, size_ratio, periodic, 7);
    NeighborSearch first(b.whole.skin);
    first.rebuild(b.whole.particles, b.whole.box, b.whole_pairs);
    give_histories_and_move(b.whole, b.whole_pairs, 8);
    b.split = b.whole;
    b.split_pairs = b.whole_pairs;
    NeighborSearch whole_search(b.whole.skin), split_search(b.split.skin);
    whole_search.rebuild(b.whole.particles, b.whole.box, b.whole_pairs);
    split_build(split_search, b.split, b.split_pairs, parts, carries);
    return b;
}

void expect_same_chunk(const PairContacts& a, const PairContacts& b, std::size_t c) {
    for (std::size_t k = a.chunk_begin(c); k < a.chunk_end(c); ++k) {
        ASSERT_EQ(a.history_slot[k], b.history_slot[k]) << "pair " << k;
        if (a.history_slot[k] == PairContacts::no_slot) continue;
        const contact::ContactHistory ha = a.history_of(k), hb = b.history_of(k);
        ASSERT_EQ(ha.tangential_force, hb.tangential_force) << "pair " << k;
        ASSERT_EQ(ha.tangential_strain_energy, hb.tangential_strain_energy) << "pair " << k;
        ASSERT_EQ(a.friction_total[k], b.friction_total[k]) << "pair " << k;
    }
    for (std::size_t block = a.chunks.first_block[c]; block < a.chunks.first_block[c + 1]; ++block)
        EXPECT_EQ(a.history_pools[block].size(), b.history_pools[block].size());
}

void expect_same_lists(const TwoBuilds& b) {
    ASSERT_EQ(b.whole.particles.id, b.split.particles.id);
    ASSERT_EQ(b.whole_pairs.row_start, b.split_pairs.row_start);
    ASSERT_EQ(b.whole_pairs.partner, b.split_pairs.partner);
    ASSERT_EQ(b.whole_pairs.chunks.first_body, b.split_pairs.chunks.first_body);
    ASSERT_EQ(b.whole_pairs.chunks.first_block, b.split_pairs.chunks.first_block);
}

std::size_t carried_histories(const PairContacts& pairs) {
    return static_cast<std::size_t>(
        std::count_if(pairs.history_slot.begin(), pairs.history_slot.end(),
                      [](auto s) { return s != PairContacts::no_slot; }));
}

const auto every_chunk = [](std::size_t) { return true; };

TEST(SplitListBuild, PartsOfANarrowPeriodicSampleJoinToTheWholeList) {
    for (const std::size_t parts : {2u, 3u, 7u}) {
        SCOPED_TRACE(parts);
        const TwoBuilds b = build_both(6000, 1.2, true, parts, every_chunk);
        expect_same_lists(b);
        ASSERT_GT(b.whole_pairs.chunks.count(), 3u);
        for (std::size_t c = 0; c < b.whole_pairs.chunks.count(); ++c)
            expect_same_chunk(b.whole_pairs, b.split_pairs, c);
        EXPECT_GT(carried_histories(b.split_pairs), 1000u);
    }
}

TEST(SplitListBuild, PartsOfAWideGradingJoinToTheWholeList) {
    {  // The large spheres' searches list pairs out of row order: the join must sort them.
        Sample s = random_sample(3000, 20.0, false, 7);
        NeighborSearch search(s.skin);
        PairContacts pairs;
        search.begin_build(s.particles, s.box, pairs);
        const std::vector<std::uint32_t> found = search.search_part(s.particles, s.box, 0, 1);
        bool in_row_order = true;
        for (std::size_t w = 2; w < found.size(); w += 2)
            in_row_order = in_row_order && found[w - 2] <= found[w];
        EXPECT_FALSE(in_row_order);
    }
    for (const std::size_t parts : {2u, 5u}) {
        SCOPED_TRACE(parts);
        const TwoBuilds b = build_both(3000, 20.0, false, parts, every_chunk);
        expect_same_lists(b);
        // The large spheres' searches list pairs out of row order: the join sorted them.
        for (std::size_t c = 0; c < b.whole_pairs.chunks.count(); ++c)
            expect_same_chunk(b.whole_pairs, b.split_pairs, c);
        EXPECT_GT(carried_histories(b.split_pairs), 500u);
    }
}

// The threads of one search cut its part into pieces joined in order: the same list. On a
// wide grading, where a row's pairs come from several pieces.
TEST(SplitListBuild, ThreadsOfOneSearchGiveTheListOfOne) {
    if (!engine::built_with_openmp()) GTEST_SKIP() << "one thread without OpenMP";
    const int before = engine::max_threads();
    engine::set_thread_count(1);
    const TwoBuilds one = build_both(6000, 20.0, false, 1, every_chunk);
    engine::set_thread_count(2);
    const TwoBuilds two = build_both(6000, 20.0, false, 1, every_chunk);
    engine::set_thread_count(before);
    ASSERT_EQ(one.split_pairs.row_start, two.split_pairs.row_start);
    ASSERT_EQ(one.split_pairs.partner, two.split_pairs.partner);
    ASSERT_EQ(one.split_pairs.history_slot, two.split_pairs.history_slot);
    for (std::size_t c = 0; c < one.split_pairs.chunks.count(); ++c)
        expect_same_chunk(one.split_pairs, two.split_pairs, c);
}

// More parts than cells with particles, some parts empty, and no particles at all.
TEST(SplitListBuild, EmptyPartsAndAnEmptySampleJoinToTheWholeList) {
    const TwoBuilds b = build_both(40, 1.2, false, 64, every_chunk);
    expect_same_lists(b);
    ASSERT_GT(b.whole_pairs.size(), 0u);
    for (std::size_t c = 0; c < b.whole_pairs.chunks.count(); ++c)
        expect_same_chunk(b.whole_pairs, b.split_pairs, c);
    Sample none;
    NeighborSearch search(1e-4);
    PairContacts pairs;
    split_build(search, none, pairs, 3, every_chunk);
    EXPECT_EQ(pairs.size(), 0u);
    EXPECT_EQ(pairs.row_start, std::vector<std::uint32_t>{0});
}

TEST(SplitListBuild, ChunksNotCarriedHoldNoHistory) {
    const auto odd_chunks = [](std::size_t c) { return c % 2 == 1; };
    const TwoBuilds b = build_both(6000, 1.2, true, 2, odd_chunks);
    expect_same_lists(b);
    const PairContacts& split = b.split_pairs;
    ASSERT_GT(split.chunks.count(), 3u);
    std::size_t carried = 0;
    for (std::size_t c = 0; c < split.chunks.count(); ++c) {
        if (odd_chunks(c)) {
            expect_same_chunk(b.whole_pairs, split, c);
            for (std::size_t k = split.chunk_begin(c); k < split.chunk_end(c); ++k)
                carried += split.history_slot[k] != PairContacts::no_slot;
            continue;
        }
        for (std::size_t k = split.chunk_begin(c); k < split.chunk_end(c); ++k)
            ASSERT_EQ(split.history_slot[k], PairContacts::no_slot) << "pair " << k;
        for (std::size_t block = split.chunks.first_block[c];
             block < split.chunks.first_block[c + 1]; ++block)
            EXPECT_EQ(split.history_pools[block].size(), 0u);
    }
    EXPECT_GT(carried, 300u);
}

}  // namespace
}  // namespace grainlab::neighbor
