// Gradings: for each kind, a drawn sample of at least 5,000 particles has d10, d30 and d60
// within 3 % of the requested curve; the requested characteristic diameters match values
// computed by hand; statistics of small sets are checked step by step; invalid curves are
// refused with a message; the draws are reproducible to the bit.
#include "grainlab/prep/grading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/portable_math.hpp"

namespace grainlab::prep {
namespace {

constexpr double mm = 1e-3;

// A medium sand (sizes in mm, percent passing by mass), linear in log d between sieves.
TabulatedGrading sand_curve() {
    return {{{0.10 * mm, 0},
             {0.15 * mm, 5},
             {0.20 * mm, 15},
             {0.25 * mm, 35},
             {0.30 * mm, 55},
             {0.40 * mm, 80},
             {0.60 * mm, 95},
             {1.00 * mm, 100}}};
}

GradingStatistics drawn(const GradingSpec& spec, std::size_t count, std::uint64_t seed = 11) {
    RandomStream random(seed);
    return grading_statistics(draw_diameters(spec, count, random));
}

// d10, d30 and d60 of the sample within `tolerance` (relative) of the requested curve.
void expect_follows_curve(const GradingSpec& spec, const GradingStatistics& s, double tolerance) {
    const CharacteristicDiameters want = requested_diameters(spec);
    EXPECT_NEAR(s.sizes.d10 / want.d10, 1.0, tolerance);
    EXPECT_NEAR(s.sizes.d30 / want.d30, 1.0, tolerance);
    EXPECT_NEAR(s.sizes.d60 / want.d60, 1.0, tolerance);
    EXPECT_GE(s.sizes.d_min, want.d_min * (1 - 1e-12));
    EXPECT_LE(s.sizes.d_max, want.d_max * (1 + 1e-12));
}

std::string refusal(const GradingSpec& spec) {
    try {
        validate(spec);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(PortableMath, LogAndCubeRootAgreeWithTheLibraryToAFewUlps) {
    for (double x = 1e-12; x < 1e12; x *= 1.37) {
        EXPECT_NEAR(portable_log(x), std::log(x), 4e-16 * std::max(1.0, std::abs(std::log(x))))
            << x;
        EXPECT_NEAR(portable_cbrt(x) / std::cbrt(x), 1.0, 1e-15) << x;
    }
    EXPECT_EQ(portable_log(1.0), 0.0);
    EXPECT_EQ(portable_cbrt(8.0), 2.0);
}

TEST(Grading, MonodisperseStatisticsAreExact) {
    const GradingSpec spec{MonodisperseGrading{0.4 * mm}};
    const GradingStatistics s = drawn(spec, 5000);
    EXPECT_EQ(s.count, 5000u);
    for (double d :
         {s.sizes.d10, s.sizes.d30, s.sizes.d50, s.sizes.d60, s.sizes.d_min, s.sizes.d_max})
        EXPECT_EQ(d, 0.4 * mm);
    EXPECT_EQ(s.sizes.coefficient_of_uniformity, 1.0);
    EXPECT_EQ(s.sizes.coefficient_of_curvature, 1.0);
    EXPECT_EQ(s.sizes.size_ratio, 1.0);
    ASSERT_EQ(s.passing_by_mass.size(), 1u);
    EXPECT_EQ(s.passing_by_mass[0].percent_passing, 100.0);
}

TEST(Grading, UniformByNumberFollowsItsMassCurve) {
    // Uniform by number in [0.2, 0.6] mm: percent passing by mass 100 (d^4 - a^4)/(b^4 - a^4),
    // so d10 = (a^4 + 0.1 (b^4 - a^4))^(1/4) = 0.3627 mm (not the 0.24 mm of the number count).
    const double a = 0.2 * mm, b = 0.6 * mm;
    const GradingSpec spec{UniformNumberGrading{a, b}};
    const auto quartic_root = [&](double f) {
        return std::pow(std::pow(a, 4) + f * (std::pow(b, 4) - std::pow(a, 4)), 0.25);
    };
    const CharacteristicDiameters want = requested_diameters(spec);
    EXPECT_NEAR(want.d10, quartic_root(0.1), 1e-15);
    EXPECT_NEAR(want.d60, quartic_root(0.6), 1e-15);
    EXPECT_NEAR(percent_passing(spec, 0.5 * mm), 100 * (0.0625 - 0.0016) / (0.1296 - 0.0016), 1e-9);
    RandomStream random(5);
    const auto diameters = draw_diameters(spec, 5000, random);
    double mean = 0.0;
    for (double d : diameters) mean += d / diameters.size();
    EXPECT_NEAR(mean / (0.5 * (a + b)), 1.0, 1e-3);  // uniform by number
    expect_follows_curve(spec, grading_statistics(diameters), 0.03);
}

TEST(Grading, CoefficientOfUniformityGivesTheLogLinearCurve) {
    // d50 = 0.3 mm, Cu = 3: d10 = d50 Cu^-0.8, d30 = d50 Cu^-0.4, d60 = d50 Cu^0.2,
    // Cc = Cu^-0.2 = 0.803, from d50/Cu = 0.1 mm to d50 Cu = 0.9 mm.
    const double d50 = 0.3 * mm, cu = 3.0;
    const GradingSpec spec{UniformityGrading{d50, cu}};
    const CharacteristicDiameters want = requested_diameters(spec);
    EXPECT_NEAR(want.d10, d50 * std::pow(cu, -0.8), 1e-16);
    EXPECT_NEAR(want.d30, d50 * std::pow(cu, -0.4), 1e-16);
    EXPECT_NEAR(want.d60, d50 * std::pow(cu, 0.2), 1e-16);
    EXPECT_NEAR(want.coefficient_of_uniformity, cu, 1e-12);
    EXPECT_NEAR(want.coefficient_of_curvature, std::pow(cu, -0.2), 1e-12);
    EXPECT_NEAR(want.d_min, 0.1 * mm, 1e-16);
    EXPECT_NEAR(want.d_max, 0.9 * mm, 1e-16);
    EXPECT_NEAR(percent_passing(spec, d50), 50.0, 1e-12);

    const GradingStatistics s = drawn(spec, 5000);
    expect_follows_curve(spec, s, 0.03);
    EXPECT_NEAR(s.sizes.coefficient_of_uniformity / cu, 1.0, 0.03);
    EXPECT_NEAR(s.sizes.coefficient_of_curvature / std::pow(cu, -0.2), 1.0, 0.03);
    // Cu = 1 is the monodisperse grading.
    EXPECT_EQ(requested_diameters(GradingSpec{UniformityGrading{d50, 1.0}}).d_max, d50);
}

TEST(Grading, TabulatedSandCurveHandComputed) {
    // Log-linear between sieves: d_X = d_a (d_b/d_a)^t, t = (X - P_a)/(P_b - P_a).
    //   d10 between 0.15 (5 %) and 0.20 (15 %), t = 0.5:  0.15 (4/3)^0.5  = 0.17321 mm
    //   d30 between 0.20 (15 %) and 0.25 (35 %), t = 0.75: 0.20 1.25^0.75  = 0.23644 mm
    //   d50 between 0.25 (35 %) and 0.30 (55 %), t = 0.75: 0.25 1.2^0.75   = 0.28663 mm
    //   d60 between 0.30 (55 %) and 0.40 (80 %), t = 0.2:  0.30 (4/3)^0.2  = 0.31777 mm
    //   Cu = 0.31777/0.17321 = 1.8346, Cc = 0.23644^2/(0.17321 x 0.31777) = 1.0157
    const GradingSpec spec{sand_curve()};
    const double d10 = 0.15 * mm * std::pow(4.0 / 3.0, 0.5);
    const double d30 = 0.20 * mm * std::pow(1.25, 0.75);
    const double d50 = 0.25 * mm * std::pow(1.2, 0.75);
    const double d60 = 0.30 * mm * std::pow(4.0 / 3.0, 0.2);
    const CharacteristicDiameters want = requested_diameters(spec);
    EXPECT_NEAR(want.d10, d10, 1e-15);
    EXPECT_NEAR(want.d30, d30, 1e-15);
    EXPECT_NEAR(want.d50, d50, 1e-15);
    EXPECT_NEAR(want.d60, d60, 1e-15);
    EXPECT_NEAR(want.coefficient_of_uniformity, 1.8346, 1e-4);
    EXPECT_NEAR(want.coefficient_of_curvature, 1.0157, 1e-4);
    EXPECT_NEAR(want.size_ratio, 10.0, 1e-12);
    EXPECT_NEAR(percent_passing(spec, 0.3 * mm), 55.0, 1e-12);
    EXPECT_NEAR(diameter_at_passing(spec, 80.0), 0.4 * mm, 1e-16);

    const GradingStatistics s = drawn(spec, 5000);
    expect_follows_curve(spec, s, 0.03);
    EXPECT_NEAR(s.sizes.coefficient_of_uniformity, 1.8346, 0.03 * 1.8346);
    EXPECT_NEAR(s.sizes.coefficient_of_curvature, 1.0157, 0.03 * 1.0157);
    // The sample's passing curve at the sieve sizes, against the table.
    for (const SievePoint& sieve : sand_curve().sieves) {
        double passing = 0.0;
        for (const PassingPoint& p : s.passing_by_mass)
            if (p.diameter <= sieve.size) passing = p.percent_passing;
        EXPECT_NEAR(passing, sieve.percent_passing, 1.5) << sieve.size;
    }
}

TEST(Grading, MassPassingTheFinestSieveTakesItsSize) {
    // 20 % of the mass passes 1 mm, the finest sieve: those particles are 1 mm.
    const GradingSpec spec{TabulatedGrading{{{1 * mm, 20}, {2 * mm, 100}}}};
    EXPECT_EQ(percent_passing(spec, 1 * mm), 20.0);
    EXPECT_EQ(diameter_at_passing(spec, 10.0), 1 * mm);
    RandomStream random(3);
    const auto diameters = draw_diameters(spec, 5000, random);
    double fine = 0.0, total = 0.0;
    for (double d : diameters) {
        total += d * d * d;
        if (d == 1 * mm) fine += d * d * d;
    }
    EXPECT_NEAR(100 * fine / total, 20.0, 0.5);
    expect_follows_curve(spec, grading_statistics(diameters), 0.03);
}

TEST(Grading, SizeRatioCapLumpsTheFinesAndKeepsTheCoarseCurve) {
    // Cu = 6 spans d50/6 to 6 d50 (ratio 36); capped at 12, the mass finer than 0.5 d50 is
    // given that size and the curve above it is unchanged.
    GradingSpec wide{UniformityGrading{1 * mm, 6.0}};
    GradingSpec capped = wide;
    capped.max_size_ratio = 12.0;
    const CharacteristicDiameters want = requested_diameters(capped);
    EXPECT_NEAR(want.d_min, 0.5 * mm, 1e-16);
    EXPECT_NEAR(want.size_ratio, 12.0, 1e-12);
    for (double d : {0.5 * mm, 0.8 * mm, 2 * mm, 5 * mm})
        EXPECT_NEAR(percent_passing(capped, d), percent_passing(wide, d), 1e-12) << d;
    EXPECT_EQ(percent_passing(capped, 0.49 * mm), 0.0);
    EXPECT_NEAR(want.d60, requested_diameters(wide).d60, 1e-15);

    const GradingStatistics s = drawn(capped, 20000);
    EXPECT_EQ(s.sizes.d_min, want.d_min);
    EXPECT_NEAR(s.sizes.d30 / want.d30, 1.0, 0.03);
    EXPECT_NEAR(s.sizes.d60 / want.d60, 1.0, 0.03);
}

TEST(Grading, InvalidCurvesAreRefusedWithAMessage) {
    const auto says = [](const GradingSpec& spec, const std::string& words) {
        const std::string m = refusal(spec);
        EXPECT_NE(m.find(words), std::string::npos) << m;
    };
    says(GradingSpec{TabulatedGrading{}}, "at least one sieve");
    says(GradingSpec{TabulatedGrading{{{0.2 * mm, 10}, {0.2 * mm, 50}, {0.4 * mm, 100}}}},
         "sieve sizes must increase, but sieve 2");
    says(GradingSpec{TabulatedGrading{{{0.1 * mm, 30}, {0.2 * mm, 20}, {0.4 * mm, 100}}}},
         "must not decrease with size, but sieve 2");
    says(GradingSpec{TabulatedGrading{{{0.1 * mm, 0}, {0.2 * mm, 90}}}},
         "must pass 100 percent, found 90");
    says(GradingSpec{TabulatedGrading{{{0.1 * mm, 0}, {0.2 * mm, 120}}}}, "[0, 100], found 120");
    says(GradingSpec{TabulatedGrading{{{-0.1 * mm, 0}, {0.2 * mm, 100}}}},
         "sieve 1 size must be a positive length");
    says(GradingSpec{UniformityGrading{0.3 * mm, 0.5}}, "at least 1, found 0.5");
    says(GradingSpec{UniformityGrading{0.0, 2.0}}, "d50 must be a positive length");
    says(GradingSpec{UniformNumberGrading{0.4 * mm, 0.2 * mm}}, "diameter_min <= diameter_max");
    says(GradingSpec{MonodisperseGrading{}}, "diameter must be a positive length");
    GradingSpec uniform{UniformNumberGrading{0.1 * mm, 3 * mm}};
    uniform.max_size_ratio = 20.0;
    says(uniform, "exceeds max_size_ratio 20");
    GradingSpec cap{UniformityGrading{0.3 * mm, 2.0}};
    cap.max_size_ratio = 0.5;
    says(cap, "max_size_ratio (d_max/d_min) must be at least 1");
    RandomStream random(1);
    EXPECT_THROW(draw_diameters(GradingSpec{UniformityGrading{0.3 * mm, 0.5}}, 10, random),
                 InputError);
    EXPECT_EQ(refusal(GradingSpec{sand_curve()}), "accepted");
}

TEST(Grading, SameSeedSameDiametersOnEveryPlatform) {
    const GradingSpec spec{sand_curve()};
    RandomStream a(42), b(42), c(43);
    const auto first = draw_diameters(spec, 5000, a), second = draw_diameters(spec, 5000, b);
    EXPECT_EQ(first, second);
    EXPECT_NE(first, draw_diameters(spec, 5000, c));
    // Pinned: only exact IEEE operations lie between the stream and these numbers.
    EXPECT_EQ(first[0], 0x1.b5b1b7cda4beep-14) << std::hexfloat << first[0];
    EXPECT_EQ(first[4999], 0x1.244a358d136e3p-13) << std::hexfloat << first[4999];
}

TEST(GradingStatistics, SmallSetByHand) {
    // Diameters 1, 1, 2: masses 1, 1, 8 of 10. Passing 20 % at 1 and 100 % at 2; the step
    // middles are 10 % at 1 and 60 % at 2, so d10 = 1, d60 = 2, and d30 = 2^0.4 (t = 0.4).
    const std::vector<double> d{2.0, 1.0, 1.0};
    const GradingStatistics s = grading_statistics(d);
    ASSERT_EQ(s.passing_by_mass.size(), 2u);
    EXPECT_NEAR(s.passing_by_mass[0].percent_passing, 20.0, 1e-12);
    EXPECT_EQ(s.passing_by_mass[1].percent_passing, 100.0);
    EXPECT_EQ(s.sizes.d10, 1.0);
    EXPECT_NEAR(s.sizes.d30, std::pow(2.0, 0.4), 1e-15);
    EXPECT_NEAR(s.sizes.d50, std::pow(2.0, 0.8), 1e-15);
    EXPECT_EQ(s.sizes.d60, 2.0);
    EXPECT_NEAR(s.sizes.coefficient_of_uniformity, 2.0, 1e-15);
    EXPECT_NEAR(s.sizes.coefficient_of_curvature, std::pow(2.0, 0.8) / 2.0, 1e-15);
    EXPECT_EQ(s.sizes.size_ratio, 2.0);
    EXPECT_NEAR(s.solid_volume, std::numbers::pi / 6.0 * 10.0, 1e-14);
    EXPECT_THROW(grading_statistics(std::vector<double>{}), InputError);
    EXPECT_THROW(grading_statistics(std::vector<double>{1.0, -1.0}), InputError);
}

}  // namespace
}  // namespace grainlab::prep
