// Property tests of the neighbour search: the Verlet lists must equal an O(N^2) brute-force
// search on random polydisperse clouds (size ratio 20, open, fully and partially periodic
// boxes, plane walls), the rebuild criterion must follow the half-skin rule, and contact
// history must follow its pair through a rebuild that re-sorts the particles, in pools of
// blocks of any length.
//
// Candidates are compared as sets of particle ids, because a rebuild sorts the store. The
// brute-force reference uses the same strict test as the engine (|d|^2 < (ri + rj + skin)^2,
// a gap below the skin) with its own minimum-image convention, so the sets must be equal
// exactly: no tolerance applies to set membership. Image shifts are checked to 1e-12 of the
// box length.
#include "grainlab/neighbor/neighbor_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/neighbor/contact_lists.hpp"
#include "grainlab/neighbor/wall_candidates.hpp"
#include "support/property_fixtures.hpp"

namespace grainlab::neighbor {
namespace {

using boundary::PeriodicBox;
using boundary::PlaneWall;
using testing::Random;

using PairSet = std::set<std::pair<ParticleId, ParticleId>>;
using WallSet = std::set<std::pair<ParticleId, std::uint16_t>>;

struct Cloud {
    ParticleStore particles;
    std::optional<PeriodicBox> box;
    std::vector<PlaneWall> walls;
    double skin = 0.0;
    double side = 0.0;  // side of the sampling cube
};

struct CloudSpec {
    std::size_t count = 1000;
    double min_radius = 1e-3;
    double size_ratio = 20.0;
    double solid_fraction = 0.6;                  // of the sampling cube; overlaps are allowed
    double skin_ratio = 1.0;                      // skin / smallest radius
    std::optional<std::array<bool, 3>> periodic;  // a box with these periodic axes
    std::uint64_t seed = 1;
};

// Radii log-uniform between the smallest and the largest (the first two particles take the
// two extremes, so the full ratio is always present); centres uniform in a cube. Along
// periodic axes the centres are drawn from three box lengths so that the rebuild has to
// wrap them.
Cloud random_cloud(const CloudSpec& s) {
    Random rng(s.seed);
    std::vector<double> radii(s.count);
    double volume = 0.0;
    for (std::size_t i = 0; i < s.count; ++i) {
        const double u = i == 0 ? 0.0 : (i == 1 ? 1.0 : rng.uniform());
        radii[i] = s.min_radius * std::pow(s.size_ratio, u);
        volume += 4.0 / 3.0 * std::numbers::pi * std::pow(radii[i], 3);
    }
    Cloud c;
    c.skin = s.skin_ratio * s.min_radius;
    c.side = std::cbrt(volume / s.solid_fraction);
    const Vec3 origin{-0.3 * c.side, 0.1 * c.side, 2.0 * c.side};
    if (s.periodic) c.box = PeriodicBox{origin, {c.side, c.side, c.side}, *s.periodic};
    for (std::size_t i = 0; i < s.count; ++i) {
        Vec3 x;
        for (int a = 0; a < 3; ++a) {
            const bool wraps = c.box && c.box->periodic[a];
            x[a] = wraps ? rng.uniform(origin[a] - c.side, origin[a] + 2.0 * c.side)
                         : rng.uniform(origin[a], origin[a] + c.side);
        }
        c.particles.add_sphere(x, radii[i], 2650.0, 0);
    }
    return c;
}

Vec3 minimum_image(Vec3 d, const std::optional<PeriodicBox>& box) {
    if (box && box->tilted()) {
        // Reduce by the rounded fractional separation, then take the shortest of the
        // neighbouring images: a search, independent of the engine's rounding.
        const Vec3 f = box->fractional(d);
        Vec3 s;
        for (int a = 0; a < 3; ++a) s[a] = box->periodic[a] ? -std::nearbyint(f[a]) : 0.0;
        d += box->cartesian(s);
        Vec3 best = d;
        const int reach[3] = {box->periodic[0], box->periodic[1], box->periodic[2]};
        for (int sz = -reach[2]; sz <= reach[2]; ++sz)
            for (int sy = -reach[1]; sy <= reach[1]; ++sy)
                for (int sx = -reach[0]; sx <= reach[0]; ++sx) {
                    const Vec3 candidate = d + box->cartesian({double(sx), double(sy), double(sz)});
                    if (norm2(candidate) < norm2(best)) best = candidate;
                }
        return best;
    }
    if (box)
        for (int a = 0; a < 3; ++a)
            if (box->periodic[a]) d[a] -= box->length[a] * std::nearbyint(d[a] / box->length[a]);
    return d;
}

std::pair<ParticleId, ParticleId> ordered(ParticleId a, ParticleId b) {
    return {std::min(a, b), std::max(a, b)};
}

PairSet brute_force_pairs(const ParticleStore& p, const std::optional<PeriodicBox>& box,
                          double skin) {
    PairSet out;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            const Vec3 d = minimum_image(p.position[j] - p.position[i], box);
            const double reach = p.radius[i] + p.radius[j] + skin;
            if (norm2(d) < reach * reach) out.insert(ordered(p.id[i], p.id[j]));
        }
    return out;
}

WallSet brute_force_walls(const ParticleStore& p, const std::vector<PlaneWall>& walls,
                          double skin) {
    WallSet out;
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (std::size_t i = 0; i < p.size(); ++i)
            if (walls[w].distance(p.position[i]) < p.radius[i] + skin)
                out.insert({p.id[i], static_cast<std::uint16_t>(w)});
    return out;
}

PairSet listed_pairs(const ParticleStore& p, const PairContacts& pairs) {
    PairSet out;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const ParticleId a = p.id[pairs.first(k)], b = p.id[pairs.second(k)];
        EXPECT_NE(a, b) << "a particle listed with itself";
        EXPECT_TRUE(out.insert(ordered(a, b)).second)
            << "pair (" << a << ", " << b << ") listed twice";
    }
    return out;
}

WallSet listed_walls(const ParticleStore& p, const WallContacts& contacts) {
    WallSet out;
    for (std::size_t k = 0; k < contacts.size(); ++k)
        EXPECT_TRUE(out.insert({p.id[contacts.particle[k]], contacts.wall[k]}).second);
    return out;
}

template <class Set>
std::string describe_difference(const Set& expected, const Set& found) {
    std::ostringstream s;
    int shown = 0;
    for (const auto& e : expected)
        if (!found.count(e) && shown++ < 5) s << " missing (" << e.first << ", " << e.second << ")";
    for (const auto& e : found)
        if (!expected.count(e) && shown++ < 10)
            s << " extra (" << e.first << ", " << e.second << ")";
    return s.str();
}

// The lists of one cloud, rebuilt the way the Simulation does it: the particle search
// re-sorts the store and rebuilds the pairs, then the wall candidates are listed on the new
// order with their history carried over by (particle id, wall).
struct Lists {
    explicit Lists(double skin, std::uint32_t block_pairs = PairChunks::max_block_pairs)
        : search(skin, block_pairs) {}
    NeighborSearch search;
    PairContacts pairs;
    WallContacts walls;
    std::vector<Vec3> wall_points;  // at the last build

    void rebuild(Cloud& c) {
        SavedWallHistory saved;
        saved.save(c.particles, walls);
        search.rebuild(c.particles, c.box, pairs);
        build_wall_candidates(c.particles, c.walls, search.skin(), saved, walls);
        wall_points.clear();
        for (const PlaneWall& w : c.walls) wall_points.push_back(w.point);
    }
    // Largest wall move since the last build, as the Simulation measures it.
    double wall_move(const Cloud& c) const {
        double move = 0.0;
        for (std::size_t w = 0; w < wall_points.size(); ++w)
            move = std::max(move, norm(c.walls[w].point - wall_points[w]));
        return move;
    }
    bool needs_rebuild(const Cloud& c) const {
        return search.needs_rebuild(c.particles, c.box, wall_move(c));
    }
};

struct BuildSummary {
    std::size_t pairs = 0;
    std::size_t image_pairs = 0;  // pairs whose partner is a periodic image
    std::size_t wall_candidates = 0;
};

// The listed pairs carry an image code; j's shifted position must be the minimum image of
// j seen from i (the force loop trusts it until the next build).
void expect_images_are_nearest(const ParticleStore& p, const PairContacts& pairs,
                               const std::optional<PeriodicBox>& box, double side) {
    const auto shifts = box ? box->shift_table() : std::array<Vec3, 27>{};
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::uint32_t i = pairs.first(k), j = pairs.second(k);
        if (!box) {
            ASSERT_EQ(pairs.image(k), boundary::no_image);
            continue;
        }
        const Vec3 used = p.position[j] + shifts[pairs.image(k)] - p.position[i];
        const Vec3 nearest = minimum_image(p.position[j] - p.position[i], box);
        ASSERT_LE(norm(used - nearest), 1e-12 * side) << "pair " << k;
    }
}

// Builds the lists of `c` and compares them with the brute-force sets of the same cloud.
BuildSummary expect_lists_match_brute_force(Cloud& c) {
    // The reference is computed before the build, on the unsorted and unwrapped store.
    const PairSet expected_pairs = brute_force_pairs(c.particles, c.box, c.skin);
    const WallSet expected_walls = brute_force_walls(c.particles, c.walls, c.skin);
    std::map<ParticleId, double> radius_of;
    for (std::size_t i = 0; i < c.particles.size(); ++i)
        radius_of[c.particles.id[i]] = c.particles.radius[i];

    Lists lists(c.skin);
    lists.rebuild(c);
    const PairContacts& pairs = lists.pairs;
    const WallContacts& walls = lists.walls;

    // Sorting is a permutation that keeps each particle's data with its id.
    EXPECT_EQ(c.particles.size(), radius_of.size());
    for (std::size_t i = 0; i < c.particles.size(); ++i)
        EXPECT_EQ(c.particles.radius[i], radius_of.at(c.particles.id[i]));

    const PairSet found_pairs = listed_pairs(c.particles, pairs);
    EXPECT_TRUE(found_pairs == expected_pairs)
        << expected_pairs.size() << " expected, " << found_pairs.size()
        << " found:" << describe_difference(expected_pairs, found_pairs);
    const WallSet found_walls = listed_walls(c.particles, walls);
    EXPECT_TRUE(found_walls == expected_walls)
        << expected_walls.size() << " expected, " << found_walls.size()
        << " found:" << describe_difference(expected_walls, found_walls);
    // The brute force on the sorted, wrapped store must agree too.
    EXPECT_TRUE(brute_force_pairs(c.particles, c.box, c.skin) == expected_pairs);
    expect_images_are_nearest(c.particles, pairs, c.box, c.side);

    BuildSummary s;
    s.pairs = found_pairs.size();
    s.wall_candidates = found_walls.size();
    for (std::size_t k = 0; k < pairs.size(); ++k)
        s.image_pairs += pairs.image(k) != boundary::no_image;
    return s;
}

PlaneWall wall(const char* name, const Vec3& point, const Vec3& normal) {
    return testing::plane_wall(name, point, normal);
}

TEST(NeighborSearch, OpenPolydisperseCloudWithWallsMatchesBruteForce) {
    CloudSpec spec;
    spec.count = 2000;
    spec.seed = 11;
    Cloud c = random_cloud(spec);
    const Vec3 lo{-0.3 * c.side, 0.1 * c.side, 2.0 * c.side};
    const Vec3 centre = lo + Vec3{0.5, 0.5, 0.5} * c.side;
    c.walls = {wall("floor", lo + Vec3{0, 0, 0.1 * c.side}, {0, 0, 1}),
               wall("roof", lo + Vec3{0, 0, 0.8 * c.side}, {0, 0, -1}),
               wall("slope", centre, {1, 1, 1})};  // cuts the cloud: particles on both sides
    const BuildSummary s = expect_lists_match_brute_force(c);
    EXPECT_GT(s.pairs, 2500u);
    EXPECT_GT(s.wall_candidates, 1000u);
    EXPECT_EQ(s.image_pairs, 0u);
}

TEST(NeighborSearch, FullyPeriodicCloudMatchesBruteForceAcrossImages) {
    CloudSpec spec;
    spec.count = 1500;
    spec.periodic = std::array<bool, 3>{true, true, true};
    spec.seed = 12;
    Cloud c = random_cloud(spec);
    const BuildSummary s = expect_lists_match_brute_force(c);
    EXPECT_GT(s.pairs, 2000u);
    EXPECT_GT(s.image_pairs, 200u);  // pairs across the faces are part of the comparison
}

// A tilted (sheared) cell: the grid in fractional coordinates finds every pair the brute
// force finds, and the image codes give the nearest image.
TEST(NeighborSearch, TiltedPeriodicCloudMatchesBruteForceAcrossImages) {
    for (const auto periodic :
         {std::array<bool, 3>{true, true, true}, std::array<bool, 3>{true, true, false}}) {
        CloudSpec spec;
        spec.count = 1500;
        spec.size_ratio = 3.0;
        spec.periodic = periodic;
        spec.seed = 21;
        Cloud c = random_cloud(spec);
        const double side = c.side;
        c.box->tilt =
            periodic[2] ? Vec3{0.45 * side, -0.3 * side, 0.4 * side} : Vec3{-0.48 * side, 0.0, 0.0};
        const BuildSummary s = expect_lists_match_brute_force(c);
        EXPECT_GT(s.pairs, 1500u);
        EXPECT_GT(s.image_pairs, 150u);
    }
}

// The pair chunks of the parallel force loop (pair_chunks.hpp) stay valid in a cell tilted
// in z as well (xz, yz): the grid's layers are layers of the fractional z, and chunks of one
// colour never touch the same particle.
TEST(NeighborSearch, PairChunksOfATiltedCellNeverShareAParticleWithinAColour) {
    CloudSpec spec;
    spec.count = 10000;
    spec.size_ratio = 1.2;
    spec.solid_fraction = 0.5;
    spec.periodic = std::array<bool, 3>{true, true, true};
    spec.seed = 22;
    Cloud c = random_cloud(spec);
    c.box->tilt = Vec3{0.3, -0.45, 0.4} * c.side;
    Lists lists(c.skin);
    lists.rebuild(c);
    const PairChunks& chunks = lists.pairs.chunks;
    ASSERT_GT(chunks.count(), 1u);  // the parallel path, not the one-chunk fall-back
    ASSERT_GE(chunks.colours, 3u);
    std::vector<std::size_t> owner;
    for (std::size_t colour = 0; colour < chunks.colours; ++colour) {
        owner.assign(c.particles.size(), chunks.count());
        for (std::size_t chunk = colour; chunk < chunks.count(); chunk += chunks.colours)
            for (std::size_t k = lists.pairs.chunk_begin(chunk); k < lists.pairs.chunk_end(chunk);
                 ++k)
                for (const std::uint32_t body : {lists.pairs.first(k), lists.pairs.second(k)}) {
                    ASSERT_TRUE(owner[body] == chunks.count() || owner[body] == chunk)
                        << "particle " << body << " in chunks " << owner[body] << " and " << chunk;
                    owner[body] = chunk;
                }
    }
}

TEST(NeighborSearch, PartiallyPeriodicCloudWithWallsMatchesBruteForce) {
    for (const auto periodic :
         {std::array<bool, 3>{true, false, true}, std::array<bool, 3>{false, false, true},
          std::array<bool, 3>{false, true, false}}) {
        CloudSpec spec;
        spec.count = 800;
        spec.periodic = periodic;
        spec.seed = 13;
        Cloud c = random_cloud(spec);
        // Walls only across open axes: a wall normal to a periodic axis would be meaningless.
        const Vec3 lo = c.box->origin;
        for (int a = 0; a < 3; ++a) {
            if (periodic[a]) continue;
            Vec3 n{}, m{};
            n[a] = 1.0;
            m[a] = -1.0;
            Vec3 near_point = lo, far_point = lo;
            near_point[a] += 0.05 * c.side;
            far_point[a] += 0.9 * c.side;
            c.walls.push_back(wall("low", near_point, n));
            c.walls.push_back(wall("high", far_point, m));
        }
        const BuildSummary s = expect_lists_match_brute_force(c);
        EXPECT_GT(s.image_pairs, 40u);
        EXPECT_GT(s.wall_candidates, 100u);
    }
}

// A periodic length between two and three cut-offs gives fewer than three cells, where the
// search falls back to one cell and the nearest image; a length of three and a half gives
// exactly three cells, where the neighbours -1, 0, +1 wrap onto distinct cells.
TEST(NeighborSearch, ShortPeriodicAxesMatchBruteForce) {
    for (const double cells_along_x : {2.2, 3.5}) {
        Random rng(14);
        Cloud c;
        const double r_min = 1e-3, r_max = 20 * r_min;
        c.skin = r_min;
        const double cutoff = 2.0 * r_max + c.skin;
        c.side = 8 * cutoff;
        c.box = PeriodicBox{
            {0, 0, 0}, {cells_along_x * cutoff, c.side, 5 * cutoff}, {true, true, true}};
        for (int i = 0; i < 1500; ++i) {
            const double r = i == 0 ? r_max : r_min * std::pow(20.0, rng.uniform() * 0.7);
            c.particles.add_sphere(
                {rng.uniform(0, c.box->length.x), rng.uniform(0, c.box->length.y),
                 rng.uniform(0, c.box->length.z)},
                r, 2650.0, 0);
        }
        const BuildSummary s = expect_lists_match_brute_force(c);
        EXPECT_GT(s.pairs, 300u) << cells_along_x;
        EXPECT_GT(s.image_pairs, 15u) << cells_along_x;
    }
}

// Clusters far apart in an open domain would ask for a huge grid; the search coarsens it.
TEST(NeighborSearch, SparseClustersInLargeDomainMatchBruteForce) {
    Random rng(15);
    Cloud c;
    const double r_min = 1e-3;
    c.skin = 0.5 * r_min;
    c.side = 1.0;
    for (int cluster = 0; cluster < 6; ++cluster) {
        const Vec3 centre = rng.in_cube(c.side);
        for (int i = 0; i < 70; ++i) {
            const double r = r_min * std::pow(20.0, rng.uniform());
            c.particles.add_sphere(centre + rng.in_cube(30 * r_min), r, 2650.0, 0);
        }
    }
    const BuildSummary s = expect_lists_match_brute_force(c);
    EXPECT_GT(s.pairs, 100u);
}

// Particles 1e300 m apart on every axis (finite, so a restored state passes its checks) ask
// for 2^30 cells per axis: the count must not wrap to zero and index past the grid.
TEST(NeighborSearch, FarApartParticlesOnEveryAxisGetABoundedGrid) {
    Cloud c;
    c.skin = 1e-4;
    c.particles.add_sphere({-1e300, -1e300, -1e300}, 1e-3, 2650.0, 0);
    c.particles.add_sphere({1e300, 1e300, 1e300}, 1e-3, 2650.0, 0);
    c.particles.add_sphere({0, 0, 0}, 1e-3, 2650.0, 0);
    c.particles.add_sphere({1.5e-3, 0, 0}, 1e-3, 2650.0, 0);
    Lists lists(c.skin);
    lists.rebuild(c);
    EXPECT_EQ(lists.pairs.size(), 1u);
    EXPECT_LT(lists.search.bytes(), std::size_t(1) << 20);
}

TEST(NeighborSearch, TinyStoresMatchBruteForce) {
    {
        Cloud empty;
        empty.skin = 1e-3;
        EXPECT_EQ(expect_lists_match_brute_force(empty).pairs, 0u);
    }
    {
        Cloud one;
        one.skin = 1e-3;
        one.particles.add_sphere({0, 0, 0}, 1e-3, 2650.0, 0);
        EXPECT_EQ(expect_lists_match_brute_force(one).pairs, 0u);
    }
    {
        // Two particles that touch only through the periodic face.
        Cloud two;
        two.skin = 1e-4;
        two.side = 1e-2;
        two.box = PeriodicBox{{0, 0, 0}, {1e-2, 1e-2, 1e-2}, {true, true, true}};
        two.particles.add_sphere({0.5e-3, 5e-3, 5e-3}, 1e-3, 2650.0, 0);
        two.particles.add_sphere({9.0e-3, 5e-3, 5e-3}, 1e-3, 2650.0, 0);
        const BuildSummary s = expect_lists_match_brute_force(two);
        EXPECT_EQ(s.pairs, 1u);
        EXPECT_EQ(s.image_pairs, 1u);
    }
}

// ---------------------------------------------------------------------------------------
// Rebuild criterion and persistence between builds.

Cloud medium_cloud(std::uint64_t seed, bool periodic) {
    CloudSpec spec;
    spec.count = 500;
    spec.seed = seed;
    if (periodic) spec.periodic = std::array<bool, 3>{true, true, true};
    Cloud c = random_cloud(spec);
    if (!periodic) {
        const Vec3 lo{-0.3 * c.side, 0.1 * c.side, 2.0 * c.side};
        c.walls = {wall("floor", lo + Vec3{0, 0, 0.2 * c.side}, {0, 0, 1}),
                   wall("side", lo + Vec3{0.7 * c.side, 0, 0}, {-1, 0.2, 0})};
    }
    return c;
}

TEST(NeighborSearch, NeedsRebuildFollowsHalfSkinRule) {
    Cloud c = medium_cloud(21, false);
    Lists lists(c.skin);
    EXPECT_TRUE(lists.needs_rebuild(c));  // never built
    lists.rebuild(c);
    EXPECT_FALSE(lists.needs_rebuild(c));

    Random rng(22);
    const std::vector<Vec3> built = c.particles.position;
    // Every particle moves, each by at most 0.49 skin: no rebuild.
    for (auto& x : c.particles.position) x += rng.direction() * (0.49 * c.skin * rng.uniform());
    c.particles.position[7] = built[7] + rng.direction() * (0.49 * c.skin);
    EXPECT_FALSE(lists.needs_rebuild(c));
    // One particle beyond half the skin: rebuild.
    c.particles.position[7] = built[7] + rng.direction() * (0.51 * c.skin);
    EXPECT_TRUE(lists.needs_rebuild(c));
    // Split over ranks (particles [0, 10) and the rest): the decision from the largest of both
    // parts, which the part without particle 7 alone does not reach.
    const std::size_t n = c.particles.size();
    const double first = lists.search.largest_move2(c.particles, c.box, 0, 10);
    const double rest = lists.search.largest_move2(c.particles, c.box, 10, n);
    EXPECT_FALSE(lists.search.needs_rebuild_after(rest, c.box, 0.0, 0.0));
    EXPECT_TRUE(lists.search.needs_rebuild_after(std::max(first, rest), c.box, 0.0, 0.0));
    EXPECT_EQ(std::max(first, rest), lists.search.largest_move2(c.particles, c.box, 0, n));

    // A wall and a particle together: 0.3 + 0.6 < 1 skin is fine, 0.45 + 0.6 > 1 is not.
    c.particles.position = built;
    c.walls[0].point += c.walls[0].normal * (0.6 * c.skin);
    c.particles.position[3] = built[3] + rng.direction() * (0.3 * c.skin);
    EXPECT_FALSE(lists.needs_rebuild(c));
    c.particles.position[3] = built[3] + rng.direction() * (0.45 * c.skin);
    EXPECT_TRUE(lists.needs_rebuild(c));
    // A wall alone beyond the skin.
    c.particles.position = built;
    c.walls[0].point = lists.wall_points[0] + c.walls[0].normal * (1.01 * c.skin);
    EXPECT_TRUE(lists.needs_rebuild(c));
    // A different particle count always asks for a rebuild.
    c.walls[0].point = lists.wall_points[0];
    EXPECT_FALSE(lists.needs_rebuild(c));
    c.particles.add_sphere({0, 0, 0}, 1e-3, 2650.0, 0);
    EXPECT_TRUE(lists.needs_rebuild(c));
}

// The point of the skin: while no particle has moved more than half the skin, every pair
// that now touches (or comes within skin - 2 max_move) is still listed, with an image code
// that still gives the nearest image even after particles crossed periodic faces.
TEST(NeighborSearch, ListStaysCompleteWhileMovesStayBelowHalfSkin) {
    for (const bool periodic : {false, true}) {
        Cloud c = medium_cloud(23, periodic);
        Lists lists(c.skin);
        lists.rebuild(c);
        const PairContacts& pairs = lists.pairs;
        const WallContacts& walls = lists.walls;
        Random rng(24);
        const double max_move = 0.45 * c.skin;
        for (auto& x : c.particles.position) x += rng.direction() * (max_move * rng.uniform());
        ASSERT_FALSE(lists.needs_rebuild(c));

        std::map<std::pair<ParticleId, ParticleId>, std::size_t> slot;
        for (std::size_t k = 0; k < pairs.size(); ++k)
            slot[ordered(c.particles.id[pairs.first(k)], c.particles.id[pairs.second(k)])] = k;
        const auto shifts = c.box ? c.box->shift_table() : std::array<Vec3, 27>{};
        const auto& p = c.particles;
        std::size_t checked = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            for (std::size_t j = i + 1; j < p.size(); ++j) {
                const Vec3 d = minimum_image(p.position[j] - p.position[i], c.box);
                const double reach = p.radius[i] + p.radius[j] + c.skin - 2.0 * max_move;
                if (norm2(d) >= reach * reach) continue;
                ++checked;
                const auto it = slot.find(ordered(p.id[i], p.id[j]));
                ASSERT_NE(it, slot.end()) << "pair " << p.id[i] << ", " << p.id[j] << " lost";
                const std::size_t k = it->second;
                const Vec3 used = p.position[pairs.second(k)] + shifts[pairs.image(k)] -
                                  p.position[pairs.first(k)];
                const Vec3 nearest =
                    minimum_image(p.position[pairs.second(k)] - p.position[pairs.first(k)], c.box);
                ASSERT_LE(norm(used - nearest), 1e-12 * c.side);
            }
        EXPECT_GT(checked, 500u);
        // Walls: every particle now within its radius + skin - max_move of a wall is listed.
        WallSet listed = listed_walls(p, walls);
        for (std::size_t w = 0; w < c.walls.size(); ++w)
            for (std::size_t i = 0; i < p.size(); ++i)
                if (c.walls[w].distance(p.position[i]) < p.radius[i] + c.skin - max_move) {
                    EXPECT_TRUE(listed.count({p.id[i], static_cast<std::uint16_t>(w)}));
                }
    }
}

TEST(NeighborSearch, ListMatchesBruteForceAfterMovesBeyondHalfSkin) {
    for (const bool periodic : {false, true}) {
        Cloud c = medium_cloud(25, periodic);
        Lists lists(c.skin);
        lists.rebuild(c);
        Random rng(26);
        for (int round = 0; round < 3; ++round) {
            // Large moves (several skins) so that the pair set really changes.
            for (auto& x : c.particles.position)
                x += rng.direction() * (4.0 * c.skin * rng.uniform());
            ASSERT_TRUE(lists.needs_rebuild(c));
            const PairSet before = listed_pairs(c.particles, lists.pairs);
            lists.rebuild(c);
            const PairSet expected = brute_force_pairs(c.particles, c.box, c.skin);
            const PairSet found = listed_pairs(c.particles, lists.pairs);
            EXPECT_TRUE(found == expected) << describe_difference(expected, found);
            EXPECT_TRUE(listed_walls(c.particles, lists.walls) ==
                        brute_force_walls(c.particles, c.walls, c.skin));
            EXPECT_FALSE(before == found);  // the moves changed the neighbourhood
            expect_images_are_nearest(c.particles, lists.pairs, c.box, c.side);
            EXPECT_FALSE(lists.needs_rebuild(c));
        }
        EXPECT_EQ(lists.search.builds(), 4u);
    }
}

// History is stored as the force on `first`. A point reflection of the whole cloud keeps
// every distance (so every pair survives) but reverses the cell order, so the re-sort flips
// the storage order of pairs in different cells and keeps it within a cell (stable sort).
// Each pair's history must come back by ids, its tangential force negated exactly when the
// order flipped, whether the pools hold whole chunks or blocks of a few pairs.
class PoolBlocks : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(PoolBlocks, HistorySurvivesResortingRebuild) {
    Cloud c = medium_cloud(27, false);
    Lists lists(c.skin, GetParam());
    lists.rebuild(c);
    PairContacts& pairs = lists.pairs;
    WallContacts& walls = lists.walls;

    // A history that identifies its pair, given as the force on the lower id. Only pairs
    // with even id sums get one; the others must come back empty.
    auto history_of = [](ParticleId lo, ParticleId hi) {
        return contact::ContactHistory{{lo + 1.0, -(hi + 1.0), 0.25 * lo}, 1.0 + lo + 0.5 * hi};
    };
    std::map<std::pair<ParticleId, ParticleId>, bool> first_was_lower;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const ParticleId a = c.particles.id[pairs.first(k)], b = c.particles.id[pairs.second(k)];
        first_was_lower[ordered(a, b)] = a < b;
        if ((a + b) % 2) continue;
        contact::ContactHistory h = history_of(std::min(a, b), std::max(a, b));
        if (a > b) h.tangential_force = -h.tangential_force;
        pairs.set_history(k, h);
    }
    for (std::size_t k = 0; k < walls.size(); ++k) {
        const ParticleId a = c.particles.id[walls.particle[k]];
        walls.history[k] = {{1.0 * a, 2.0 * walls.wall[k], 3.0}, 0.5 * a};
    }
    const std::size_t old_pairs = pairs.size(), old_walls = walls.size();

    for (auto& x : c.particles.position) x = -x;
    for (auto& w : c.walls) {
        w.point = -w.point;
        w.normal = -w.normal;
    }
    lists.rebuild(c);
    ASSERT_EQ(pairs.size(), old_pairs);
    ASSERT_EQ(walls.size(), old_walls);

    std::size_t flipped = 0, kept = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const ParticleId a = c.particles.id[pairs.first(k)], b = c.particles.id[pairs.second(k)];
        const auto key = ordered(a, b);
        ASSERT_TRUE(first_was_lower.count(key));
        ((a < b) != first_was_lower[key] ? flipped : kept) += 1;
        const contact::ContactHistory h = pairs.history_of(k);
        if ((a + b) % 2) {
            EXPECT_EQ(h.tangential_force, Vec3{});
            EXPECT_EQ(h.tangential_strain_energy, 0.0);
            continue;
        }
        contact::ContactHistory expected = history_of(key.first, key.second);
        if (a > b) expected.tangential_force = -expected.tangential_force;
        // A copy and a negation: exact.
        EXPECT_EQ(h.tangential_force, expected.tangential_force) << a << ", " << b;
        EXPECT_EQ(h.tangential_strain_energy, expected.tangential_strain_energy);
    }
    EXPECT_GT(flipped, 100u);
    EXPECT_GT(kept, 100u);
    for (std::size_t k = 0; k < walls.size(); ++k) {
        const ParticleId a = c.particles.id[walls.particle[k]];
        const contact::ContactHistory& h = walls.history[k];
        EXPECT_EQ(h.tangential_force, (Vec3{1.0 * a, 2.0 * walls.wall[k], 3.0}));
        EXPECT_EQ(h.tangential_strain_energy, 0.5 * a);
    }
}

INSTANTIATE_TEST_SUITE_P(NeighborSearch, PoolBlocks,
                         ::testing::Values(PairChunks::max_block_pairs, 7u, 1u));

// Every chunk's pairs are cut into consecutive blocks of the set length, its last one
// shorter, none crossing into the next chunk; each block has a pool.
TEST(NeighborSearch, BlocksCutEveryChunkWithoutCrossingIt) {
    CloudSpec spec;
    spec.count = 10000;
    spec.size_ratio = 1.2;
    spec.solid_fraction = 0.5;
    spec.periodic = std::array<bool, 3>{true, true, true};
    spec.seed = 24;
    Cloud c = random_cloud(spec);
    for (const std::uint32_t block_pairs : {PairChunks::max_block_pairs, 100u, 7u}) {
        SCOPED_TRACE(block_pairs);
        Lists lists(c.skin, block_pairs);
        lists.rebuild(c);
        const PairContacts& pairs = lists.pairs;
        const PairChunks& chunks = pairs.chunks;
        ASSERT_GT(chunks.count(), 1u);
        ASSERT_EQ(chunks.block_pairs, block_pairs);
        ASSERT_EQ(chunks.first_block.size(), chunks.count() + 1);
        ASSERT_EQ(chunks.first_block[0], 0u);
        ASSERT_EQ(pairs.history_pools.size(), chunks.blocks());
        for (std::size_t chunk = 0; chunk < chunks.count(); ++chunk) {
            const std::size_t listed = pairs.chunk_end(chunk) - pairs.chunk_begin(chunk);
            EXPECT_EQ(chunks.first_block[chunk + 1] - chunks.first_block[chunk],
                      (listed + block_pairs - 1) / block_pairs);
            for (std::size_t k = pairs.chunk_begin(chunk); k < pairs.chunk_end(chunk); ++k)
                ASSERT_EQ(pairs.block_of(k), chunks.first_block[chunk] +
                                                 (k - pairs.chunk_begin(chunk)) / block_pairs);
        }
        // One block per chunk at the default length on this sample, many at the others.
        if (block_pairs == PairChunks::max_block_pairs)
            EXPECT_EQ(chunks.blocks(), chunks.count());
        else
            EXPECT_GT(chunks.blocks(), 3 * chunks.count());
    }
}

}  // namespace
}  // namespace grainlab::neighbor
