// The tilted periodic cell (boundary/periodic_box.hpp): image shifts, wrapping, nearest
// image and perpendicular widths against hand-computed values, and the flip of a tilt beyond
// half an edge to the same lattice.
#include "grainlab/boundary/periodic_box.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace grainlab {
namespace {

using boundary::PeriodicBox;

// lx = 4, ly = 5, lz = 6; a = (4, 0, 0), b = (1, 5, 0), c = (-1, 2, 6).
PeriodicBox tilted_box() {
    PeriodicBox box{{1, 2, 3}, {4, 5, 6}, {true, true, true}};
    box.tilt = {1.0, -1.0, 2.0};  // xy, xz, yz
    return box;
}

void expect_vec(const Vec3& found, const Vec3& expected, double tolerance = 1e-12) {
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(found[a], expected[a], tolerance) << "axis " << a;
}

TEST(TiltedCell, ShiftIsTheSumOfEdgeVectors) {
    const PeriodicBox box = tilted_box();
    expect_vec(box.shift(PeriodicBox::encode(1, 0, 0)), {4, 0, 0});
    expect_vec(box.shift(PeriodicBox::encode(0, 1, 0)), {1, 5, 0});
    expect_vec(box.shift(PeriodicBox::encode(0, 0, 1)), {-1, 2, 6});
    // -a + b - c = (-4 + 1 + 1, 5 - 2, -6)
    expect_vec(box.shift(PeriodicBox::encode(-1, 1, -1)), {-2, 3, -6});
    EXPECT_DOUBLE_EQ(box.volume(), 120.0);
}

TEST(TiltedCell, FractionalCoordinatesInvertTheShape) {
    const PeriodicBox box = tilted_box();
    const Vec3 s{0.25, -0.5, 0.75};
    // H s = (4 0.25 + 1 (-0.5) + (-1) 0.75, 5 (-0.5) + 2 0.75, 6 0.75) = (-0.25, -1, 4.5)
    expect_vec(box.cartesian(s), {-0.25, -1.0, 4.5});
    expect_vec(box.fractional({-0.25, -1.0, 4.5}), s);
}

TEST(TiltedCell, WrapMapsIntoThePrimaryCellByLatticeVectors) {
    const PeriodicBox box = tilted_box();
    // origin + H (0.2, 0.3, 0.4) + 2a - b + 3c
    const Vec3 inside = box.origin + box.cartesian({0.2, 0.3, 0.4});
    const Vec3 outside = inside + box.cartesian({2, -1, 3});
    expect_vec(box.wrap(outside), inside);
    const Vec3 s = box.fractional(box.wrap(outside) - box.origin);
    for (int a = 0; a < 3; ++a) {
        EXPECT_GE(s[a], 0.0);
        EXPECT_LT(s[a], 1.0);
    }
}

TEST(TiltedCell, NearestImageRoundsTheFractionalSeparation) {
    const PeriodicBox box = tilted_box();
    const Vec3 xi = box.origin + box.cartesian({0.05, 0.05, 0.05});
    const Vec3 xj = box.origin + box.cartesian({0.95, 0.9, 0.97});
    // Fractional separation (0.9, 0.85, 0.92) rounds to (1, 1, 1): the image -a - b - c.
    Vec3 d;
    const auto code = box.nearest_image(xi, xj, d);
    EXPECT_EQ(code, PeriodicBox::encode(-1, -1, -1));
    expect_vec(d, box.cartesian({-0.1, -0.15, -0.08}));
}

TEST(TiltedCell, PerpendicularWidthsAreVolumeOverFaceArea) {
    const PeriodicBox box = tilted_box();
    // |a x b| = lx ly = 20; c x a = (0, 24, -8), |.| = sqrt(640);
    // b x c = (30, -6, 1 2 - 5 (-1)) = (30, -6, 7), |.| = sqrt(985).
    EXPECT_NEAR(box.perpendicular_width(2), 6.0, 1e-12);
    EXPECT_NEAR(box.perpendicular_width(1), 120.0 / std::sqrt(640.0), 1e-12);
    EXPECT_NEAR(box.perpendicular_width(0), 120.0 / std::sqrt(985.0), 1e-12);
}

TEST(TiltedCell, FlipKeepsTheLattice) {
    PeriodicBox box{{0, 0, 0}, {4, 5, 6}, {true, true, true}};
    box.tilt = {2.6, 1.0, 3.1};  // xy > lx/2, yz > ly/2
    const PeriodicBox before = box;
    ASSERT_TRUE(box.reduce_tilt());
    // yz: c - b = (1 - 2.6, 3.1 - 5, 6); xz = -1.6 within lx/2; xy: b - a = (-1.4, 5, 0).
    expect_vec(box.tilt, {-1.4, -1.6, -1.9});
    EXPECT_FALSE(box.reduce_tilt());
    // Every new edge is an integer combination of the old ones, and the volume is the same.
    for (int e = 0; e < 3; ++e) {
        const Vec3 s = before.fractional(box.edge(e));
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(s[a], std::round(s[a]), 1e-12);
    }
    EXPECT_DOUBLE_EQ(box.volume(), before.volume());
    // The same point wraps to positions that differ by a lattice vector of both cells.
    const Vec3 x{7.3, -2.2, 13.1};
    const Vec3 s = before.fractional(box.wrap(x) - before.wrap(x));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(s[a], std::round(s[a]), 1e-12);
}

}  // namespace
}  // namespace grainlab
