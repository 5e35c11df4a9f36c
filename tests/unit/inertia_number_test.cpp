// The inertia number I = strain_rate d50 sqrt(rho / p') (GDR MiDi 2004) and its limits.
#include "grainlab/analysis/inertia_number.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace grainlab::analysis {
namespace {

TEST(InertiaNumber, HandComputed) {
    // 0.5 /s, d50 = 1.2 mm, quartz at 500 kPa: 0.5 x 1.2e-3 x sqrt(2670 / 5e5).
    EXPECT_NEAR(inertia_number(0.5, 1.2e-3, 2670.0, 5e5), 4.38452e-5, 1e-10);
    EXPECT_DOUBLE_EQ(inertia_number(-0.5, 1.2e-3, 2670.0, 5e5),
                     inertia_number(0.5, 1.2e-3, 2670.0, 5e5));  // extension too
}

TEST(InertiaNumber, ScalesAsTheRateAndAsOneOverTheRootOfThePressure) {
    const double i = inertia_number(0.1, 1e-3, 2650.0, 1e5);
    EXPECT_NEAR(inertia_number(0.2, 1e-3, 2650.0, 1e5), 2.0 * i, 1e-15);
    EXPECT_NEAR(inertia_number(0.1, 1e-3, 2650.0, 4e5), 0.5 * i, 1e-15);
}

TEST(InertiaNumber, NoDeformationIsZeroAndNoConfinementIsInfinite) {
    EXPECT_EQ(inertia_number(0.0, 1e-3, 2650.0, 0.0), 0.0);
    EXPECT_TRUE(std::isinf(inertia_number(0.1, 1e-3, 2650.0, 0.0)));
}

}  // namespace
}  // namespace grainlab::analysis
