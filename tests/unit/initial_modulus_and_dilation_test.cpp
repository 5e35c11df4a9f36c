// Paper 003's initial Young's modulus (Table 6.2) and rates of dilation (Table 6.4) on
// synthetic biaxial series with hand-computed answers.
#include <gtest/gtest.h>

#include <vector>

#include "grainlab/analysis/dilatancy_angle.hpp"
#include "grainlab/analysis/dilation_rates.hpp"
#include "grainlab/analysis/initial_modulus.hpp"

namespace grainlab::analysis {
namespace {

// A biaxial test in the plane, eps_a in steps of `step`: q = 3e4 (N/m) per unit strain up to
// `bend`, then 1e4 per unit strain up to the peak at `peak`, then constant; eps_v rises at 0.4
// (contraction) up to the peak, falls at 0.3 (dilation) up to 3 `peak`, then stays.
struct SyntheticBiaxial {
    std::vector<double> eps_a, eps_v, sigma1, sigma3, q, p;

    SyntheticBiaxial(double step, double bend, double peak, int samples) {
        const double s3 = 570.0;
        for (int i = 0; i < samples; ++i) {
            const double e = step * i;
            const double qi =
                3e4 * std::min(e, bend) + 1e4 * std::clamp(e - bend, 0.0, peak - bend);
            const double vi = 0.4 * std::min(e, peak) - 0.3 * std::clamp(e - peak, 0.0, 2.0 * peak);
            eps_a.push_back(e);
            eps_v.push_back(vi);
            q.push_back(qi);
            sigma3.push_back(s3);
            sigma1.push_back(s3 + qi);
            p.push_back(s3 + qi / 2.0);
        }
    }
    TriaxialSeries series() const { return {eps_a, eps_v, sigma1, sigma3, q, p, true}; }
};

TEST(InitialModulus, TheSlopeOfTheInitialBranch) {
    // Linear to 1 %, past the 0.5 % of the fit: E_i is the branch's slope, to round-off.
    const SyntheticBiaxial t(1e-4, 0.01, 0.02, 400);
    const auto e = initial_young_modulus(t.series(), 0.02);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(e->young_modulus, 3e4, 1e-9 * 3e4);
    EXPECT_DOUBLE_EQ(e->strain_range, initial_modulus_strain);
    EXPECT_EQ(e->samples, 51u);  // eps_a = 0 to 0.005 in steps of 1e-4
}

TEST(InitialModulus, AnEarlyPeakHalvesTheRange) {
    // The peak at 0.4 %, the bend at 0.2 %: a fit to 0.5 % would mix in the softer branch
    // (slope below 3e4); half the strain to the peak keeps to the initial one.
    const SyntheticBiaxial t(1e-4, 0.002, 0.004, 200);
    const auto e = initial_young_modulus(t.series(), 0.004);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(e->strain_range, 0.002, 1e-15);
    EXPECT_NEAR(e->young_modulus, 3e4, 1e-9 * 3e4);
}

TEST(InitialModulus, TooFewSamplesInTheRangeGiveNothing) {
    // Rows every 0.3 %: only eps_a = 0 and 0.003 lie within 0.5 %.
    const SyntheticBiaxial t(3e-3, 0.01, 0.02, 40);
    EXPECT_FALSE(initial_young_modulus(t.series(), 0.02).has_value());
}

TEST(DilationRates, AtThePeakAtMostAndAtTheEnd) {
    // Rows every 0.1 %, the peak at 2 % (sample 20): raw central differences.
    const SyntheticBiaxial t(1e-3, 0.01, 0.02, 200);
    const auto d = dilation_rates(t.series(), 20, 0);
    ASSERT_TRUE(d.has_value());
    // At the turn the central difference spans both branches: -(0.4 - 0.3) / 2.
    EXPECT_NEAR(d->at_peak, -0.05, 1e-9);
    EXPECT_NEAR(d->maximum, 0.3, 1e-9);
    EXPECT_NEAR(d->at_end, 0.0, 1e-12);
    // Five-row averages: the peak's rate is the mean of 0.4, 0.4, 0.05 (sign: contraction) and
    // two of -0.3; the dilating branch is long enough to keep 0.3 whole.
    const auto smooth = dilation_rates(t.series(), 20, 2);
    ASSERT_TRUE(smooth.has_value());
    EXPECT_NEAR(smooth->at_peak, -(0.4 + 0.4 + 0.05 - 0.3 - 0.3) / 5.0, 1e-9);
    EXPECT_NEAR(smooth->maximum, 0.3, 1e-9);
    EXPECT_NEAR(smooth->at_end, 0.0, 1e-12);
    // The largest rate of dilation is the dilatancy angle's steepest rate, sign reversed.
    EXPECT_NEAR(smooth->maximum, -steepest_dilatancy_angle(t.series(), 2)->rate, 1e-15);
}

TEST(DilationRates, AContractingSampleHasNegativeRates) {
    // The peak never comes within the series: eps_v rises at 0.4 throughout.
    const SyntheticBiaxial t(1e-3, 0.5, 1.0, 100);
    const auto d = dilation_rates(t.series(), 99, 2);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->at_peak, -0.4, 1e-9);
    EXPECT_NEAR(d->maximum, -0.4, 1e-9);
    EXPECT_NEAR(d->at_end, -0.4, 1e-9);
}

}  // namespace
}  // namespace grainlab::analysis
