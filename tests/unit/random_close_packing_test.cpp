// The random close packing fraction of a set of radii (prep/random_close_packing.hpp,
// Desmond & Weeks 2014): 0.634 for equal spheres, raised by the polydispersity delta and,
// for a skewed set, by S delta^2, checked against the two-point distribution's closed-form
// moments (a fraction p of radius b, the rest of radius a: delta = (b - a) sqrt(p (1 - p)) /
// <r>, S = (1 - 2 p) / sqrt(p (1 - p))).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grainlab/prep/random_close_packing.hpp"

namespace grainlab {
namespace {

double two_point_expected(double a, double b, double p) {
    const double mean = (1.0 - p) * a + p * b;
    const double delta = (b - a) * std::sqrt(p * (1.0 - p)) / mean;
    const double skewness = (1.0 - 2.0 * p) / std::sqrt(p * (1.0 - p));
    return 0.634 + 0.0658 * delta + 0.0857 * skewness * delta * delta;
}

std::vector<double> two_point(double a, double b, int of_a, int of_b) {
    std::vector<double> r(of_a, a);
    r.insert(r.end(), of_b, b);
    return r;
}

TEST(RandomClosePacking, EqualSpheres) {
    EXPECT_EQ(prep::random_close_packing_fraction(std::vector<double>(10, 1e-3)), 0.634);
    EXPECT_EQ(prep::random_close_packing_fraction({}), 0.634);
}

TEST(RandomClosePacking, SymmetricAndSkewedTwoPointSets) {
    // Symmetric: S = 0, delta = 0.1 / 1.1.
    EXPECT_NEAR(prep::random_close_packing_fraction(two_point(1.0, 1.2, 50, 50)),
                0.634 + 0.0658 / 11.0, 1e-14);
    // A quarter of large spheres: S = 1.1547, delta = 0.3464, phi = 0.6687.
    const double skewed = prep::random_close_packing_fraction(two_point(1.0, 2.0, 300, 100));
    EXPECT_NEAR(skewed, two_point_expected(1.0, 2.0, 0.25), 1e-13);
    EXPECT_NEAR(skewed, 0.66867, 1e-5);
    // The same set scaled: a common growth factor leaves it unchanged.
    EXPECT_NEAR(prep::random_close_packing_fraction(two_point(1.4, 2.8, 300, 100)), skewed, 1e-13);
    // A quarter of small spheres: S < 0 lowers it.
    EXPECT_NEAR(prep::random_close_packing_fraction(two_point(1.0, 2.0, 100, 300)),
                two_point_expected(1.0, 2.0, 0.75), 1e-13);
}

}  // namespace
}  // namespace grainlab
