// p', q and eta of paper 002, eqs 10-11, on stress states with known invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grainlab/analysis/stress_invariants.hpp"

namespace grainlab::analysis {
namespace {

TEST(StressInvariants, IsotropicStateHasNoDeviator) {
    const StressTensor s{5e5, 0, 0, 0, 5e5, 0, 0, 0, 5e5};
    EXPECT_DOUBLE_EQ(mean_stress(s), 5e5);
    EXPECT_DOUBLE_EQ(deviator_stress(s), 0.0);
    EXPECT_DOUBLE_EQ(stress_ratio(s), 0.0);
}

TEST(StressInvariants, TriaxialCompressionGivesSigma1MinusSigma3) {
    // sigma_z = 300 kPa, sigma_x = sigma_y = 100 kPa: p' = 500/3 kPa, q = 200 kPa.
    const StressTensor s{1e5, 0, 0, 0, 1e5, 0, 0, 0, 3e5};
    EXPECT_NEAR(mean_stress(s), 5e5 / 3.0, 1e-9);
    EXPECT_NEAR(deviator_stress(s), 2e5, 1e-9);
    EXPECT_NEAR(stress_ratio(s), 1.2, 1e-14);
}

TEST(StressInvariants, PureShearGivesRootThreeTau) {
    const double tau = 1e4;
    const StressTensor s{0, tau, 0, tau, 0, 0, 0, 0, 0};
    EXPECT_NEAR(deviator_stress(s), std::sqrt(3.0) * tau, 1e-9);
    EXPECT_DOUBLE_EQ(stress_ratio(s), 0.0);  // no mean stress
}

TEST(StressInvariants, UsesTheSymmetricPartOfShear) {
    const StressTensor asymmetric{2e5, 3e4, 0, 1e4, 2e5, 0, 0, 0, 2e5};
    const StressTensor symmetric{2e5, 2e4, 0, 2e4, 2e5, 0, 0, 0, 2e5};
    EXPECT_DOUBLE_EQ(deviator_stress(asymmetric), deviator_stress(symmetric));
    EXPECT_DOUBLE_EQ(shear(asymmetric, 0, 1), 2e4);
}

TEST(StressInvariants, DeviatorIsInvariantUnderRotation) {
    // The triaxial state above rotated by 30 degrees about x keeps q = 200 kPa.
    const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    const double syy = 1e5 * c * c + 3e5 * s * s, szz = 1e5 * s * s + 3e5 * c * c;
    const double syz = (3e5 - 1e5) * c * s;
    const StressTensor rotated{1e5, 0, 0, 0, syy, syz, 0, syz, szz};
    EXPECT_NEAR(deviator_stress(rotated), 2e5, 1e-9);
    EXPECT_NEAR(mean_stress(rotated), 5e5 / 3.0, 1e-9);
}

// 2D (docs/theory/two-dimensions.md): principal stresses s1 = 300 kPa and s2 = 100 kPa in the
// plane, rotated by 30 degrees about z: p = 200 kPa, q = s1 - s2 = 200 kPa, eta = 1 and
// sin(phi) = eta / 2 = (s1 - s2)/(s1 + s2); the zero szz of a layer is not part of them.
TEST(StressInvariants, InThePlaneTheyAreThoseOfMohrsCircle) {
    const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    const double sxx = 3e5 * c * c + 1e5 * s * s, syy = 3e5 * s * s + 1e5 * c * c;
    const double sxy = (3e5 - 1e5) * c * s;
    const StressTensor plane{sxx, sxy, 0, sxy, syy, 0, 0, 0, 0};
    EXPECT_NEAR(mean_stress(plane, true), 2e5, 1e-9);
    EXPECT_NEAR(deviator_stress(plane, true), 2e5, 1e-9);
    EXPECT_NEAR(stress_ratio(plane, true), 1.0, 1e-15);
    EXPECT_NEAR(stress_ratio(plane, true) / 2, (3e5 - 1e5) / (3e5 + 1e5), 1e-15);
    // Not planar: the 3D invariants of the same tensor, szz = 0 included.
    EXPECT_DOUBLE_EQ(mean_stress(plane, false), mean_stress(plane));
    EXPECT_DOUBLE_EQ(deviator_stress(plane, false), deviator_stress(plane));
}

}  // namespace
}  // namespace grainlab::analysis
