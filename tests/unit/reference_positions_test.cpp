// The compressed reference positions of the rebuild criterion: every decoded position must
// lie within error() of the stored one, error() must stay within the fixed-point rounding
// bound (half a step of a power-of-two scale: span / 2,097,150 per component), and a saved
// state must decode to the same bits.
#include "grainlab/neighbor/reference_positions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include "grainlab/engine/state_archive.hpp"
#include "support/property_fixtures.hpp"

namespace grainlab::neighbor {
namespace {

using testing::Random;

// sqrt(3) components of span / 2,097,150 each, with room for the double roundings.
double rounding_bound(double span) { return std::sqrt(3.0) * span / 2097150.0 * (1.0 + 1e-6); }

void expect_within_error(const ReferencePositions& ref, const std::vector<Vec3>& x) {
    ASSERT_EQ(ref.size(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        ASSERT_LE(norm(ref[i] - x[i]), ref.error()) << "particle " << i;
}

TEST(ReferencePositions, DecodedWithinErrorForBlocksSpanningTheBox) {
    // Uniform in the box, so every block spans it nearly all; sizes not multiples of 64.
    for (const double side : {0.05, 10.0}) {
        Random rng(17);
        std::vector<Vec3> x(1000 + 37);
        for (Vec3& p : x) p = Vec3{3.0, -1.0, 0.5} + rng.in_cube(0.5 * side);
        ReferencePositions ref;
        ref.store(x);
        expect_within_error(ref, x);
        EXPECT_GT(ref.error(), 0.0);
        EXPECT_LE(ref.error(), rounding_bound(side)) << "side " << side;
    }
}

TEST(ReferencePositions, CompactBlockRoundsFinely) {
    // One block of 64 grains in a 5 mm cube far from the origin, as a few cells are.
    Random rng(5);
    std::vector<Vec3> x(64);
    for (Vec3& p : x) p = Vec3{0.3, -0.2, 1.0} + rng.in_cube(0.0025);
    ReferencePositions ref;
    ref.store(x);
    expect_within_error(ref, x);
    EXPECT_LE(ref.error(), rounding_bound(0.005));  // 4.1e-9 m
    EXPECT_LE(ref.error(), 4.2e-9);
}

TEST(ReferencePositions, CoincidentAndEmptyStoresAreExact) {
    ReferencePositions ref;
    ref.store({});
    EXPECT_EQ(ref.size(), 0u);
    EXPECT_EQ(ref.error(), 0.0);
    const std::vector<Vec3> x(70, Vec3{0.1, 0.2, 0.3});
    ref.store(x);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(ref[i], x[i]);
    EXPECT_EQ(ref.error(), 0.0);
}

TEST(ReferencePositions, BytesAreEightPerParticleAndPerBlockData) {
    std::vector<Vec3> x(6400);
    Random rng(3);
    for (Vec3& p : x) p = rng.in_cube(0.01);
    ReferencePositions ref;
    ref.store(x);
    EXPECT_LE(ref.bytes(), x.size() * 8 + (x.size() / 64) * 32);
    EXPECT_GE(ref.bytes(), x.size() * 8);
}

TEST(ReferencePositions, StateRoundTripDecodesIdentically) {
    Random rng(11);
    std::vector<Vec3> x(500);
    for (Vec3& p : x) p = rng.in_cube(0.02);
    ReferencePositions saved;
    saved.store(x);
    std::stringstream buffer;
    engine::StateWriter writer(buffer);
    saved.transfer_state(writer);
    ReferencePositions restored;
    engine::StateReader reader(buffer, "buffer", buffer.str().size());
    restored.transfer_state(reader);
    ASSERT_EQ(restored.size(), saved.size());
    EXPECT_EQ(restored.error(), saved.error());
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(restored[i], saved[i]) << i;
}

}  // namespace
}  // namespace grainlab::neighbor
