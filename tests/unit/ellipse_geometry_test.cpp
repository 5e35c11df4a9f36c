// Contact geometry of ellipses in the plane (contact/ellipse_geometry.hpp) against the cases
// with exact answers: two ellipses touching end to end or side by side on their axes; an
// ellipse on a line at any angle, of the line and of the ellipse; the disc formula in the
// limit a = b; the symmetry under swapping the bodies and under a rigid motion of the pair;
// the end of a segment. Random pairs of elongated ellipses are checked against a brute-force
// minimum over 100,000 directions, and a warm start from the last normal against the cold
// search, and random ellipses against segments the same way. Tolerances: 1e-15 m absolute on overlaps of micrometres between millimetre bodies
// (a few ulps of the 1e-3 m terms that cancel), 1e-12 on unit normals.
#include "grainlab/contact/ellipse_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace grainlab::contact {
namespace {

constexpr double mm = 1e-3, pi = std::numbers::pi;

Vec3 rotated(const Vec3& v, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x - s * v.y, s * v.x + c * v.y, 0.0};
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tolerance, const char* what) {
    EXPECT_NEAR(a.x, b.x, tolerance) << what;
    EXPECT_NEAR(a.y, b.y, tolerance) << what;
}

// The overlap by brute force: the least g(n) over `count` directions.
double brute_force_overlap(const Ellipse& a, const Ellipse& b, int count) {
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < count; ++k) {
        const Vec3 n{std::cos(2 * pi * k / count), std::sin(2 * pi * k / count), 0.0};
        least = std::min(least, support_distance(a, n) + support_distance(b, n) -
                                    dot(n, b.center - a.center));
    }
    return least;
}

TEST(EllipseGeometry, EllipsesOnTheirAxesTouchEndToEndAndSideBySide) {
    const double overlap = 2e-3 * mm;
    for (double turn : {0.0, 0.5 * pi, 0.3}) {  // the pair and its axis rotated together
        const Ellipse a{{}, 3 * mm, 2 * mm, turn};
        // End to end along the long axes: a_A + a_B - distance.
        const Ellipse tip{rotated({7 * mm - overlap, 0, 0}, turn), 4 * mm, 1.5 * mm, turn};
        const auto c = ellipse_contact(a, tip);
        ASSERT_TRUE(c);
        EXPECT_NEAR(c->overlap, overlap, 1e-15);
        expect_vec_near(c->normal, rotated({1, 0, 0}, turn), 1e-12, "normal");
        expect_vec_near(c->point, rotated({3 * mm - 0.5 * overlap, 0, 0}, turn), 1e-15, "point");
        // Side by side along the short axes: b_A + b_B - distance.
        const Ellipse side{rotated({0, 3.5 * mm - overlap, 0}, turn), 4 * mm, 1.5 * mm, turn};
        const auto s = ellipse_contact(a, side);
        ASSERT_TRUE(s);
        EXPECT_NEAR(s->overlap, overlap, 1e-15);
        expect_vec_near(s->normal, rotated({0, 1, 0}, turn), 1e-12, "normal");
    }
}

TEST(EllipseGeometry, AnEllipseOnALineAtAnyAngleOverlapsByItsSupportLessItsHeight) {
    const double overlap = 1e-3 * mm, a = 4 * mm, b = 3 * mm;
    for (double line : {0.0, 0.7, -2.0})  // the line's direction
        for (double tilt : {0.0, 0.4, 1.1, pi / 2, 2.5}) {  // the ellipse's angle to the line
            // Height of the centre above the line: the support along the line's normal,
            // sqrt(a^2 sin^2 + b^2 cos^2) of the angle to the line, less the overlap.
            const double support = std::hypot(a * std::sin(tilt), b * std::cos(tilt));
            const Vec3 up = rotated({0, 1, 0}, line);
            const Ellipse e{rotated({0.3 * mm, support - overlap, 0}, line), a, b, line + tilt};
            const Segment floor{rotated({-20 * mm, 0, 0}, line), rotated({20 * mm, 0, 0}, line)};
            const auto c = ellipse_segment_contact(e, floor);
            ASSERT_TRUE(c) << line << " " << tilt;
            EXPECT_NEAR(c->overlap, overlap, 2e-15) << line << " " << tilt;
            expect_vec_near(c->normal, -up, 1e-12, "normal");
            // Halfway between the ellipse's lowest point and its foot on the line.
            const Vec3 lowest = support_point(e, -up);
            expect_vec_near(c->point, lowest + up * (0.5 * overlap), 1e-15, "point");
            // Lifted clear of the line, nothing.
            Ellipse lifted = e;
            lifted.center += up * (2 * overlap);
            EXPECT_FALSE(ellipse_segment_contact(lifted, floor));
        }
}

TEST(EllipseGeometry, DiscsAreTheEllipsesOfEqualAxes) {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const double r1 = (0.5 + unit(random)) * mm, r2 = (0.5 + unit(random)) * mm;
        const double overlap = 1e-2 * unit(random) * std::min(r1, r2);
        const Vec3 n = rotated({1, 0, 0}, 2 * pi * unit(random));
        const Ellipse a{{unit(random) * mm, unit(random) * mm, 0}, r1, r1, 2 * pi * unit(random)};
        const Ellipse b{a.center + n * (r1 + r2 - overlap), r2, r2, 2 * pi * unit(random)};
        const auto c = ellipse_contact(a, b);
        ASSERT_TRUE(c);
        EXPECT_NEAR(c->overlap, overlap, 1e-15);
        expect_vec_near(c->normal, n, 1e-9, "normal");  // g is flat to second order in theta
        expect_vec_near(c->point, a.center + n * (r1 - 0.5 * overlap), 1e-14, "point");
    }
}

// Random pairs of elongated ellipses (aspect ratios up to 4), overlapping by up to a few
// tenths of the smaller semi-axis: the overlap is the brute-force minimum (to its sampling error,
// g'' (pi / 200000)^2 / 2 < 5e-12 m for g'' up to 20 mm, and never above it), symmetric under
// a swap and invariant under a rigid motion, and a warm start gives the cold search's answer.
TEST(EllipseGeometry, RandomPairsAreSymmetricInvariantAndTheTrueMinimum) {
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int touching = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Ellipse a{{}, (1 + 3 * unit(random)) * mm, 1 * mm, 2 * pi * unit(random)};
        Ellipse b{{}, (1 + 3 * unit(random)) * mm, 1 * mm, 2 * pi * unit(random)};
        const Vec3 n = rotated({1, 0, 0}, 2 * pi * unit(random));
        // The slabs of the two along n touch at this distance; nearer by 1 to 15 %, most
        // pairs overlap (others are apart along another direction).
        const double slabs = support_distance(a, n) + support_distance(b, n);
        b.center = n * (slabs * (0.85 + 0.14 * unit(random)));
        const auto c = ellipse_contact(a, b);
        const double brute = brute_force_overlap(a, b, 100000);
        if (!c) {  // apart: some direction separates them
            EXPECT_LE(brute, 0.0) << trial;
            continue;
        }
        ++touching;
        EXPECT_LE(c->overlap, brute + 1e-17) << trial;
        EXPECT_NEAR(c->overlap, brute, 2e-11) << trial;

        const auto swapped = ellipse_contact(b, a);
        ASSERT_TRUE(swapped);
        EXPECT_NEAR(swapped->overlap, c->overlap, 1e-16) << trial;
        expect_vec_near(swapped->normal, -c->normal, 1e-9, "swapped normal");
        expect_vec_near(swapped->point, c->point, 1e-13, "swapped point");

        const double turn = 2 * pi * unit(random);
        const Vec3 shift{5 * mm * unit(random), -3 * mm * unit(random), 0};
        const Ellipse ma{rotated(a.center, turn) + shift, a.a, a.b, a.angle + turn};
        const Ellipse mb{rotated(b.center, turn) + shift, b.a, b.b, b.angle + turn};
        const auto moved = ellipse_contact(ma, mb);
        ASSERT_TRUE(moved);
        EXPECT_NEAR(moved->overlap, c->overlap, 1e-16 + 1e-12 * c->overlap) << trial;
        expect_vec_near(moved->normal, rotated(c->normal, turn), 1e-9, "moved normal");

        // The next step, a little moved, from this step's normal.
        Ellipse nb = b;
        nb.center += Vec3{1e-3 * mm, -2e-3 * mm, 0};
        nb.angle += 1e-3;
        const auto warm = ellipse_contact(a, nb, c->normal_angle), cold = ellipse_contact(a, nb);
        ASSERT_EQ(warm.has_value(), cold.has_value());
        if (warm) {
            EXPECT_NEAR(warm->overlap, cold->overlap, 1e-17) << trial;
        }
    }
    EXPECT_GT(touching, 80);  // about half: the others are checked apart
}

// Random ellipses against random segments near them: the brute-force minimum of
// g(n) = h_E(n) + |n . (q - p)| / 2 - n . (middle - centre), as for the pairs, its kinks at
// the face normals included.
TEST(EllipseGeometry, RandomSegmentsAgreeWithTheBruteForceMinimum) {
    std::mt19937_64 random(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int touching = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Ellipse e{{}, (1 + 3 * unit(random)) * mm, 1 * mm, 2 * pi * unit(random)};
        const Vec3 u = rotated({1, 0, 0}, 2 * pi * unit(random));
        const Vec3 middle = rotated({1, 0, 0}, 2 * pi * unit(random)) * (3 * mm * unit(random));
        const double half = (0.2 + 4 * unit(random)) * mm;
        const Segment s{middle - u * half, middle + u * half};
        // g has a kink at the face normals, where sampling errs to first order: they are
        // sampled exactly, with the 100,000 directions.
        const auto g = [&](const Vec3& n) {
            return support_distance(e, n) + std::abs(dot(n, u)) * half - dot(n, middle - e.center);
        };
        double brute = std::min(g(rotated(u, pi / 2)), g(rotated(u, -pi / 2)));
        for (int k = 0; k < 100000; ++k)
            brute = std::min(brute, g({std::cos(2 * pi * k / 100000), std::sin(2 * pi * k / 100000), 0}));
        const auto c = ellipse_segment_contact(e, s);
        if (!c) {
            EXPECT_LE(brute, 0.0) << trial;
            continue;
        }
        ++touching;
        EXPECT_LE(c->overlap, brute + 1e-17) << trial;
        EXPECT_NEAR(c->overlap, brute, 2e-11) << trial;
    }
    EXPECT_GT(touching, 40);
}

TEST(EllipseGeometry, ApartBodiesDoNotTouch) {
    const Ellipse a{{}, 3 * mm, 1 * mm, 0.0};
    EXPECT_FALSE(ellipse_contact(a, {{7 * mm + 1e-9, 0, 0}, 4 * mm, 1 * mm, 0.0}));
    EXPECT_FALSE(ellipse_contact(a, {{0, 2 * mm + 1e-9, 0}, 4 * mm, 1 * mm, 0.0}));
    // Within each other's bounding discs, but apart: a thin ellipse beside a long one's end.
    EXPECT_FALSE(ellipse_contact(a, {{3.2 * mm, 1.2 * mm, 0}, 1 * mm, 0.2 * mm, 0.0}));
}

TEST(EllipseGeometry, ADiscPastTheEndOfASegmentTouchesItsEndPoint) {
    const double r = 1 * mm, overlap = 1e-3 * mm;
    const Segment s{{0, 0, 0}, {10 * mm, 0, 0}};
    for (double angle : {pi, 0.75 * pi, -0.6 * pi}) {
        const Vec3 out = rotated({1, 0, 0}, angle);  // from the end point to the centre
        const Ellipse disc{out * (r - overlap), r, r, 0.0};
        const auto c = ellipse_segment_contact(disc, s);
        ASSERT_TRUE(c) << angle;
        EXPECT_NEAR(c->overlap, overlap, 1e-15) << angle;
        expect_vec_near(c->normal, -out, 1e-9, "normal");
        // Halfway between the disc's deepest point, -out overlap, and the end point.
        expect_vec_near(c->point, out * (-0.5 * overlap), 1e-15, "point");
    }
}

}  // namespace
}  // namespace grainlab::contact
