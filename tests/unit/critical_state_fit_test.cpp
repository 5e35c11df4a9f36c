// Critical-state line fit (q = M p', e = Gamma - lambda ln p') and the state parameter
// psi_0 = e_0 - e_cs(p'_0) (paper 002, Fig 2, Table 1), on end points with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grainlab/analysis/critical_state_line.hpp"

namespace grainlab::analysis {
namespace {

TEST(CriticalStateFit, RecoversAnExactLine) {
    // M = 0.687, Gamma = 0.9, lambda = 0.05 with p_ref = 1 kPa.
    const std::vector<double> p{1e5, 3e5, 5e5, 1e6};
    std::vector<double> q, e;
    for (double pi : p) {
        q.push_back(0.687 * pi);
        e.push_back(0.9 - 0.05 * std::log(pi / 1e3));
    }
    const CriticalStateLine line = fit_critical_state_line(p, q, e);
    EXPECT_NEAR(line.critical_ratio, 0.687, 1e-14);
    EXPECT_NEAR(line.gamma, 0.9, 1e-12);
    EXPECT_NEAR(line.lambda, 0.05, 1e-12);
    EXPECT_NEAR(line.r_squared_void_ratio, 1.0, 1e-12);
    // psi_0 of a sample at e_0 = 0.55, p'_0 = 500 kPa: 0.55 - (0.9 - 0.05 ln 500).
    EXPECT_NEAR(line.state_parameter(0.55, 5e5), 0.55 - 0.9 + 0.05 * std::log(500.0), 1e-12);
    EXPECT_NEAR(line.state_parameter(line.void_ratio(2e5), 2e5), 0.0, 1e-15);
}

TEST(CriticalStateFit, LeastSquaresThroughTheOriginAndOnScatteredVoidRatios) {
    // M = sum p q / sum p^2 = (1e5 1.3e5 + 2e5 2.3e5) / (1e10 + 4e10) = 5.9e10 / 5e10 = 1.18.
    // e at ln(p / p_ref) = 0, 1, 2 is 0.8, 0.78, 0.74: slope = -0.03, intercept 0.8 - ... with
    // mean x = 1, mean e = 0.7733...: lambda = 0.03, Gamma = 0.77333 + 0.03 = 0.80333.
    const std::vector<double> p{1e5, 2e5}, q{1.3e5, 2.3e5}, e2{0.6, 0.58};
    EXPECT_NEAR(fit_critical_state_line(p, q, e2).critical_ratio, 1.18, 1e-14);
    const double pref = 1e5;
    const std::vector<double> p3{pref, pref * std::exp(1.0), pref * std::exp(2.0)};
    const std::vector<double> q3{1e5, 2e5, 3e5}, e3{0.8, 0.78, 0.74};
    const CriticalStateLine line = fit_critical_state_line(p3, q3, e3, pref);
    EXPECT_NEAR(line.lambda, 0.03, 1e-12);
    EXPECT_NEAR(line.gamma, 2.32 / 3.0 + 0.03, 1e-12);
    EXPECT_NEAR(line.reference_pressure, pref, 0.0);
}

TEST(CriticalStateFit, GammaShiftsWithTheReferencePressure) {
    // e = Gamma_1kPa - lambda ln(p / 1 kPa) = (Gamma_1kPa + lambda ln 1000) - lambda ln(p / 1 Pa).
    const std::vector<double> p{2e5, 8e5}, q{2e5, 8e5};
    const std::vector<double> e{0.7 - 0.04 * std::log(200.0), 0.7 - 0.04 * std::log(800.0)};
    const CriticalStateLine kpa = fit_critical_state_line(p, q, e);
    const CriticalStateLine pa = fit_critical_state_line(p, q, e, 1.0);
    EXPECT_NEAR(kpa.gamma, 0.7, 1e-12);
    EXPECT_NEAR(pa.gamma, 0.7 + 0.04 * std::log(1000.0), 1e-12);
    EXPECT_NEAR(pa.state_parameter(0.5, 4e5), kpa.state_parameter(0.5, 4e5), 1e-12);
}

TEST(CriticalStateFit, RejectsUnusableEndPoints) {
    const std::vector<double> one{1e5}, none{};
    EXPECT_THROW(fit_critical_state_line(one, one, std::vector<double>{0.6}),
                 std::invalid_argument);
    const std::vector<double> p{1e5, -1e5}, q{1e5, 1e5}, e{0.6, 0.5};
    EXPECT_THROW(fit_critical_state_line(p, q, e), std::invalid_argument);
    const std::vector<double> same_p{1e5, 1e5};
    EXPECT_THROW(fit_critical_state_line(same_p, q, e), std::invalid_argument);
    EXPECT_THROW(fit_critical_state_line(p, q, none), std::invalid_argument);
}

}  // namespace
}  // namespace grainlab::analysis
