// Macro parameters of a triaxial test (paper 001, eqs 1-3), critical state, K0 (paper 003,
// chapter 5), G and kappa (paper 002), on synthetic series with hand-computed answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "grainlab/analysis/dilatancy_angle.hpp"
#include "grainlab/analysis/earth_pressure_at_rest.hpp"
#include "grainlab/analysis/elastic_moduli.hpp"
#include "grainlab/analysis/friction_angles.hpp"
#include "grainlab/analysis/moving_average.hpp"
#include "grainlab/analysis/peak_strength.hpp"
#include "grainlab/analysis/secant_modulus.hpp"
#include "grainlab/analysis/steady_state.hpp"

namespace grainlab::analysis {
namespace {

// A dense-sand-like drained test at sigma3 = 100 kPa, eps_a from 0 to 0.30 in steps of 0.001:
// - eps_a <= 0.01: q = 3e7 eps_a (peak 300 kPa at 1 %), eps_v = 0.4 eps_a (nu = 0.3);
// - 0.01 < eps_a <= 0.05: q falls linearly to 200 kPa, eps_v falls at d eps_v/d eps_a = -0.5;
// - after: q = 200 kPa, eps_v constant: eta = q / p' = 200 / (100 + 200/3) = 1.2.
struct SyntheticTest {
    std::vector<double> eps_a, eps_v, sigma1, sigma3, q, p;

    explicit SyntheticTest(int samples = 301) {
        const double s3 = 1e5;
        for (int i = 0; i < samples; ++i) {
            const double e = 0.001 * i;
            double qi, vi;
            if (e <= 0.01 + 1e-12) {
                qi = 3e7 * e;
                vi = 0.4 * e;
            } else if (e <= 0.05 + 1e-12) {
                qi = 3e5 - 1e5 * (e - 0.01) / 0.04;
                vi = 0.004 - 0.5 * (e - 0.01);
            } else {
                qi = 2e5;
                vi = 0.004 - 0.5 * 0.04;
            }
            eps_a.push_back(e);
            eps_v.push_back(vi);
            sigma3.push_back(s3);
            sigma1.push_back(s3 + qi);
            q.push_back(qi);
            p.push_back(s3 + qi / 3.0);
        }
    }
    TriaxialSeries series() const { return {eps_a, eps_v, sigma1, sigma3, q, p}; }
};

constexpr double deg = std::numbers::pi / 180.0;

TEST(MacroParameters, SecantModulusAndPoissonRatioAtHalfPeak) {
    const SyntheticTest t;
    const auto m = secant_modulus_at_half_peak(t.series());
    ASSERT_TRUE(m.has_value());
    // q_50 = 150 kPa at eps_a = 0.005: E50 = 3e7 Pa; eps_r = (0.4 - 1)/2 eps_a: nu50 = 0.3.
    EXPECT_NEAR(m->deviator_stress, 1.5e5, 1e-6);
    EXPECT_NEAR(m->axial_strain, 0.005, 1e-12);
    EXPECT_NEAR(m->young_modulus / 3e7, 1.0, 1e-9);
    EXPECT_NEAR(m->poisson_ratio, 0.3, 1e-9);
}

TEST(MacroParameters, SecantModulusInterpolatesBetweenSamples) {
    // Three samples, q = 0, 100, 300 kPa at eps_a = 0, 0.01, 0.02: q_50 = 150 kPa lies a quarter of
    // the way into the second interval, eps_a50 = 0.0125, E50 = 150e3 / 0.0125 = 1.2e7 Pa.
    const std::vector<double> eps_a{0.0, 0.01, 0.02}, eps_v{0.0, 0.0, 0.0}, q{0.0, 1e5, 3e5};
    const auto m = secant_modulus_at_half_peak({eps_a, eps_v, {}, {}, q, {}});
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->axial_strain, 0.0125, 1e-15);
    EXPECT_NEAR(m->young_modulus / 1.2e7, 1.0, 1e-12);
    EXPECT_NEAR(m->poisson_ratio, 0.5, 1e-12);  // constant volume
}

TEST(MacroParameters, PeakStrengthAndPeakFrictionAngle) {
    const SyntheticTest t;
    const PeakStrength peak = peak_strength(t.series());
    EXPECT_NEAR(peak.deviator_stress, 3e5, 1e-6);
    EXPECT_NEAR(peak.axial_strain, 0.01, 1e-12);
    EXPECT_EQ(peak.index, 10u);
    // R = 400 / 100 = 4: sin phi = 3 / 5 (eq 2).
    EXPECT_NEAR(peak.principal_ratio, 4.0, 1e-12);
    EXPECT_NEAR(peak.friction_angle, std::asin(0.6), 1e-12);
}

TEST(MacroParameters, PeakThenDropIsDetectedOnlyWhenTheCurveSoftens) {
    const SyntheticTest t;
    const auto drop = detect_peak_then_drop(t.q, 0.05);
    ASSERT_TRUE(drop.has_value());
    EXPECT_EQ(drop->peak_index, 10u);
    EXPECT_NEAR(drop->relative_drop, 1.0 / 3.0, 1e-12);
    EXPECT_FALSE(detect_peak_then_drop(t.q, 0.4).has_value());  // a 33 % drop is not 40 %

    const std::vector<double> hardening{0.0, 1e5, 1.5e5, 1.8e5, 1.9e5, 1.95e5};
    EXPECT_FALSE(detect_peak_then_drop(hardening, 0.01).has_value());
}

TEST(MacroParameters, DilatancyAngleFromSteepestDilation) {
    const SyntheticTest t;
    const auto psi = steepest_dilatancy_angle(t.series(), 0);
    ASSERT_TRUE(psi.has_value());
    // r = -0.5: sin psi = 0.5 / 2.5 = 0.2; and eq 3 back: -2 (0.2) / (1 - 0.2) = -0.5.
    EXPECT_NEAR(psi->rate, -0.5, 1e-9);
    EXPECT_NEAR(psi->angle, std::asin(0.2), 1e-9);
    EXPECT_GT(psi->axial_strain, 0.01);
    EXPECT_LT(psi->axial_strain, 0.05);
    EXPECT_NEAR(-2.0 * std::sin(psi->angle) / (1.0 - std::sin(psi->angle)), psi->rate, 1e-9);
}

TEST(MacroParameters, SmoothingKeepsNoiseOutOfTheDilatancyAngle) {
    // eps_v = -0.2 eps_a + 2e-5 sin(2 i): the raw central-difference rate swings by up to
    // +-0.02 about -0.2 and its minimum overstates the dilation. Summed over a window of
    // 2 x 10 + 1 rates the central differences telescope to four noise values, so the
    // smoothed rate is off by at most 4 (2e-5) / (21 x 0.002) = 0.0019 (a little more where
    // the window reaches the one-sided end rate): tolerance 0.0025 on the rate, 0.0015 on psi
    // (d psi / d r = 0.41 here).
    std::vector<double> eps_a, eps_v;
    for (int i = 0; i < 201; ++i) {
        eps_a.push_back(0.001 * i);
        eps_v.push_back(-0.2 * 0.001 * i + 2e-5 * std::sin(2.0 * i));
    }
    const TriaxialSeries series{eps_a, eps_v, {}, {}, {}, {}};
    const auto raw = steepest_dilatancy_angle(series, 0);
    const auto smoothed = steepest_dilatancy_angle(series, 10);
    ASSERT_TRUE(raw.has_value() && smoothed.has_value());
    EXPECT_LT(raw->rate, -0.215);
    EXPECT_NEAR(smoothed->rate, -0.2, 0.0025);
    EXPECT_NEAR(smoothed->angle, std::asin(0.2 / 2.2), 0.0015);
}

TEST(MacroParameters, CriticalStateAtTheEndOfASteadyTest) {
    const SyntheticTest t;
    const SteadyStateCriteria criteria{0.05, 0.01, 0.01};
    const SteadyStateCheck check = check_steady_state(t.series(), criteria);
    EXPECT_TRUE(check.reached);
    EXPECT_EQ(check.samples, 51u);  // eps_a from 0.25 to 0.30
    EXPECT_NEAR(check.dilatancy_rate, 0.0, 1e-12);
    const auto cs = critical_state_at_end(t.series(), criteria);
    ASSERT_TRUE(cs.has_value());
    // M = 1.2: sin phi_cs = 3.6 / 7.2 = 1/2, phi_cs = 30 degrees.
    EXPECT_NEAR(cs->stress_ratio, 1.2, 1e-12);
    EXPECT_NEAR(cs->friction_angle, 30.0 * deg, 1e-12);
    EXPECT_NEAR(cs->deviator_stress, 2e5, 1e-6);
}

TEST(MacroParameters, NoSteadyStateWhileStillDilatingOrHardening) {
    const SyntheticTest t(40);  // ends at eps_a = 0.039, still softening and dilating
    const SteadyStateCriteria criteria{0.02, 0.01, 0.01};
    const SteadyStateCheck check = check_steady_state(t.series(), criteria);
    EXPECT_FALSE(check.reached);
    EXPECT_NEAR(check.dilatancy_rate, -0.5, 1e-9);
    EXPECT_FALSE(critical_state_at_end(t.series(), criteria).has_value());
    // A window wider than the whole test cannot be at steady state.
    EXPECT_FALSE(check_steady_state(t.series(), {1.0, 10.0, 10.0}).reached);
}

TEST(MacroParameters, EarthPressureAtRestOverLoadingWithJakyAngle) {
    // Seating below 10 kPa at K = 0.9, virgin loading to 1 MPa at K0 = 0.5, then unloading at
    // K = 0.8 (locked-in horizontal stress): only the loading range counts.
    std::vector<double> sv, sh;
    for (int i = 1; i <= 5; ++i) {
        sv.push_back(2e3 * i);
        sh.push_back(0.9 * 2e3 * i);
    }
    for (int i = 1; i <= 100; ++i) {
        sv.push_back(1e4 * i);
        sh.push_back(0.5 * 1e4 * i);
    }
    for (int i = 1; i <= 50; ++i) {
        sv.push_back(1e6 - 1e4 * i);
        sh.push_back(0.8 * (1e6 - 1e4 * i));
    }
    const auto k = earth_pressure_at_rest(sv, sh, {1e4, 2e6});
    ASSERT_TRUE(k.has_value());
    EXPECT_EQ(k->samples, 101u);  // 10 kPa (the last seating point) to 1 MPa
    EXPECT_NEAR(k->k0, (0.9 + 100 * 0.5) / 101.0, 1e-12);
    const auto k_above_seating = earth_pressure_at_rest(sv, sh, {1.5e4, 2e6});
    ASSERT_TRUE(k_above_seating.has_value());
    EXPECT_NEAR(k_above_seating->k0, 0.5, 1e-12);
    EXPECT_NEAR(k_above_seating->friction_angle, 30.0 * deg, 1e-12);  // 1 - sin 30 = 0.5
}

TEST(MacroParameters, ShearModulusFromAProbe) {
    // q = q0 + 3 G eps_q, G = 150 MPa, eps_q up to 5e-7 (paper 002's probe size).
    std::vector<double> q, eps_q;
    for (int i = 0; i <= 10; ++i) {
        eps_q.push_back(5e-8 * i);
        q.push_back(2e4 + 3.0 * 1.5e8 * 5e-8 * i);
    }
    EXPECT_NEAR(shear_modulus_from_probe(q, eps_q) / 1.5e8, 1.0, 1e-9);
}

TEST(MacroParameters, SwellingIndexFromIsotropicUnloading) {
    // Loading e = 0.65 - 0.05 ln(p / 50 kPa) to 800 kPa, unloading kappa = 0.005 to 100 kPa,
    // then reloading (ignored).
    std::vector<double> p, e;
    for (double pi = 5e4; pi <= 8e5 + 1; pi *= 1.2) {
        p.push_back(pi);
        e.push_back(0.65 - 0.05 * std::log(pi / 5e4));
    }
    const double p_max = 8e5, e_max = 0.65 - 0.05 * std::log(16.0);
    p.push_back(p_max);
    e.push_back(e_max);
    for (double pi = p_max / 1.1; pi >= 1e5; pi /= 1.1) {
        p.push_back(pi);
        e.push_back(e_max - 0.005 * std::log(pi / p_max));
    }
    p.push_back(3e5);
    e.push_back(e.back() - 0.001);
    const auto line = swelling_line_from_unloading(p, e);
    ASSERT_TRUE(line.has_value());
    EXPECT_NEAR(line->kappa, 0.005, 1e-12);
    EXPECT_NEAR(line->r_squared, 1.0, 1e-12);
    EXPECT_FALSE(
        swelling_line_from_unloading(std::vector<double>{1e5, 2e5}, std::vector<double>{0.6, 0.59})
            .has_value());  // never unloaded
}

TEST(MacroParameters, FrictionAngleConversions) {
    EXPECT_NEAR(friction_angle_from_principal_ratio(3.0), 30.0 * deg, 1e-14);
    EXPECT_NEAR(friction_angle_from_stress_ratio(1.2), 30.0 * deg, 1e-14);
    EXPECT_NEAR(stress_ratio_from_friction_angle(30.0 * deg), 1.2, 1e-14);
    EXPECT_NEAR(jaky_friction_angle(0.5), 30.0 * deg, 1e-14);
    EXPECT_NEAR(dilatancy_angle_from_rate(0.0), 0.0, 1e-15);
    EXPECT_NEAR(degrees(std::numbers::pi / 6.0), 30.0, 1e-13);
}

TEST(MovingAverage, CentredWindowShrinksAtTheEnds) {
    const std::vector<double> spike{0, 0, 0, 3, 0, 0, 0};
    const std::vector<double> smoothed = moving_average(spike, 1);
    const std::vector<double> expected{0, 0, 1, 1, 1, 0, 0};
    for (std::size_t i = 0; i < spike.size(); ++i) EXPECT_NEAR(smoothed[i], expected[i], 1e-15);

    std::vector<double> line;
    for (int i = 0; i < 20; ++i) line.push_back(2.0 + 0.5 * i);
    const std::vector<double> kept = moving_average(line, 50);
    for (std::size_t i = 0; i < line.size(); ++i) EXPECT_NEAR(kept[i], line[i], 1e-12);
}

}  // namespace
}  // namespace grainlab::analysis
