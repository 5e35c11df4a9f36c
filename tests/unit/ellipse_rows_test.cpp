// Bodies of the plane in rows (prep/ellipse_rows.hpp, paper 003 section 4.1): the count on a
// square lattice of pitch 2 r (1 + gap) across the region, filled from its floor up, so that no
// two bounding circles overlap; orientations uniform in [0, pi), the same for the same seed;
// a region too small is refused naming how many fit.
#include "grainlab/prep/ellipse_rows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grainlab/core/errors.hpp"

namespace {

using namespace grainlab;

prep::RowsRequest mold(std::size_t count) {
    prep::RowsRequest q;
    q.count = count;
    q.bounding_radius = 0.002;
    q.region_min = {0.0, 0.0, 0.0};
    q.region_max = {0.1, 0.15, 0.0};
    q.seed = 3;
    return q;
}

TEST(EllipseRows, FillTheRegionFromItsFloorWithBoundingCirclesApart) {
    const auto bodies = prep::place_in_rows(mold(800));
    ASSERT_EQ(bodies.size(), 800u);
    const double pitch = 2.0 * 0.002 * 1.05;  // 4.2 mm: 23 to a 100 mm row
    double sum = 0.0, lowest = 1.0, highest = 0.0;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        const Vec3& x = bodies[k].position;
        EXPECT_NEAR(x.y, (static_cast<double>(k / 23) + 0.5) * pitch, 1e-15) << k;
        EXPECT_GE(x.x - 0.002, 0.0);
        EXPECT_LE(x.x + 0.002, 0.1);
        EXPECT_EQ(x.z, 0.0);
        for (std::size_t j = 0; j < k; ++j) {
            const Vec3 d = bodies[j].position - x;
            ASSERT_GE(std::sqrt(d.x * d.x + d.y * d.y), pitch * (1.0 - 1e-12)) << j << " " << k;
        }
        EXPECT_GE(bodies[k].orientation, 0.0);
        EXPECT_LT(bodies[k].orientation, std::numbers::pi);
        sum += bodies[k].orientation;
        lowest = std::min(lowest, bodies[k].orientation);
        highest = std::max(highest, bodies[k].orientation);
    }
    // Uniform: the mean within 4 standard errors (pi / sqrt(12 n)) of pi / 2, both ends reached.
    EXPECT_NEAR(sum / 800.0, 0.5 * std::numbers::pi,
                4.0 * std::numbers::pi / std::sqrt(12.0 * 800.0));
    EXPECT_LT(lowest, 0.02);
    EXPECT_GT(highest, std::numbers::pi - 0.02);
    const auto again = prep::place_in_rows(mold(800));
    for (std::size_t k = 0; k < bodies.size(); ++k)
        EXPECT_EQ(again[k].orientation, bodies[k].orientation);
}

TEST(EllipseRows, ARegionTooSmallIsRefusedSayingHowManyFit) {
    try {
        prep::place_in_rows(mold(900));  // 35 rows of 23 = 805
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("holds 805 (35 rows of 23)"), std::string::npos)
            << e.what();
    }
}

}  // namespace
