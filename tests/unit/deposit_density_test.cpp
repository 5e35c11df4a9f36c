// The density of a deposit as paper 003 measures it (analysis/deposit_density.hpp): the share
// of a disc's area below a chord, and the closed form of a lattice: a square lattice of discs
// (or of ellipses a by b at pitches 2a and 2b, turned or not as the lattice allows) filling a
// mold has D(h) = pi / 4 at every row of centres, so its density is pi / 4 whatever the count
// averaged; particles outside the mold are not counted.
#include "grainlab/analysis/deposit_density.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace grainlab;

TEST(DepositDensity, TheShareOfADiscBelowAChord) {
    EXPECT_EQ(analysis::disc_area_below(-1.5), 0.0);
    EXPECT_EQ(analysis::disc_area_below(1.0), 1.0);
    EXPECT_NEAR(analysis::disc_area_below(0.0), 0.5, 1e-16);
    for (const double t : {0.1, 0.5, 0.9})
        EXPECT_NEAR(analysis::disc_area_below(t) + analysis::disc_area_below(-t), 1.0, 1e-15);
    // At t = cos(theta / 2)... the segment of a chord at half the radius: (2 pi / 3 + sqrt 3 / 4)
    // of pi r^2 lies below (the area of the cap above is pi / 3 - sqrt(3) / 4).
    EXPECT_NEAR(analysis::disc_area_below(0.5),
                1.0 - (std::numbers::pi / 3.0 - std::sqrt(3.0) / 4.0) / std::numbers::pi, 1e-15);
}

ParticleStore lattice(double a, double b, int columns, int rows, bool ellipses, double angle) {
    ParticleStore p;
    p.discs = true;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            p.add_sphere({(2 * i + 1) * a, (2 * j + 1) * b, 0.0}, std::max(a, b), 1000.0, 0);
            if (ellipses) {
                p.semi_minor.push_back(std::min(a, b));
                p.orientation.push_back(angle);
            }
        }
    return p;
}

TEST(DepositDensity, ASquareLatticeFillsAQuarterPiOfItsMold) {
    const analysis::MoldSection mold{0.0, 0.0, 0.1, 0.5};
    const auto discs =
        analysis::deposit_density(lattice(0.0025, 0.0025, 20, 40, false, 0.0), mold, 200);
    ASSERT_TRUE(discs.has_value());
    EXPECT_NEAR(discs->solids_fraction, std::numbers::pi / 4.0, 1e-14);
    EXPECT_EQ(discs->particles, 800u);
    EXPECT_EQ(discs->heights, 200u);
    EXPECT_NEAR(discs->median_height, 41 * 0.0025, 1e-15);  // the 401st centre, row 20
    // Ellipses of semi-axes 2.5 mm across and 1.5 mm up: their major axis along x (angle 0),
    // or a major axis along y turned a quarter turn (a b = 1.5 by 2.5 mm lattice).
    const auto flat =
        analysis::deposit_density(lattice(0.0025, 0.0015, 20, 40, true, 0.0), mold, 50);
    ASSERT_TRUE(flat.has_value());
    EXPECT_NEAR(flat->solids_fraction, std::numbers::pi / 4.0, 1e-14);
    ParticleStore upright = lattice(0.00125, 0.0025, 40, 40, true, std::numbers::pi / 2.0);
    const auto standing = analysis::deposit_density(upright, mold, 200);
    ASSERT_TRUE(standing.has_value());
    EXPECT_NEAR(standing->solids_fraction, std::numbers::pi / 4.0, 1e-12);
    // Grains beside the mold, below its floor or above its walls are not in it.
    ParticleStore p = lattice(0.0025, 0.0025, 20, 40, false, 0.0);
    p.add_sphere({0.2, 0.05, 0.0}, 0.0025, 1000.0, 0);
    p.add_sphere({0.05, -0.05, 0.0}, 0.0025, 1000.0, 0);
    p.add_sphere({0.05, 0.6, 0.0}, 0.0025, 1000.0, 0);
    EXPECT_EQ(analysis::deposit_density(p, mold, 200)->particles, 800u);
    EXPECT_FALSE(analysis::deposit_density(lattice(0.0025, 0.0025, 1, 1, false, 0.0), mold, 200));
}

}  // namespace
