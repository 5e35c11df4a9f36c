// Work equations of paper 002 (eqs 15-26), the elastic/plastic split (eqs 19-22) and the
// plastic dilatancy, on increments and paths with hand-computed answers.
#include "grainlab/analysis/work_equations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "grainlab/analysis/plastic_dilatancy.hpp"
#include "grainlab/analysis/strain_split.hpp"

namespace grainlab::analysis {
namespace {

// p' = 100 kPa, q = 60 kPa (eta = 0.6), M = 1.2; total (d eps_v, d eps_q) = (1e-3, 2e-3),
// plastic (6e-4, 1.5e-3).
TEST(WorkEquations, OneIncrementByHand) {
    const WorkTerms w = work_increment(1e5, 6e4, {1e-3, 2e-3}, {6e-4, 1.5e-3}, 1.2);
    EXPECT_NEAR(w.distortional, 120.0, 1e-10);  // 6e4 * 2e-3
    EXPECT_NEAR(w.volumetric, 100.0, 1e-10);    // 1e5 * 1e-3
    EXPECT_NEAR(w.input, 220.0, 1e-10);
    EXPECT_NEAR(w.plastic, 150.0, 1e-10);               // 6e4 * 1.5e-3 + 1e5 * 6e-4
    EXPECT_NEAR(w.cam_clay, 180.0, 1e-10);              // 1.2 * 1e5 * 1.5e-3
    EXPECT_NEAR(w.cam_clay_total_shear, 240.0, 1e-10);  // 1.2 * 1e5 * 2e-3
    const double norm = std::sqrt(3.6e-6);              // sqrt((1.8e-3)^2 + (6e-4)^2)
    EXPECT_NEAR(w.modified_cam_clay, 1e5 * norm, 1e-10);
    // p'_c = 1e5 (1.44 + 0.36) / 1.44 = 125 kPa.
    EXPECT_NEAR(consolidation_pressure(1e5, 6e4, 1.2), 1.25e5, 1e-9);
    EXPECT_NEAR(w.free_energy, 37.5, 1e-10);  // 62.5e3 * 6e-4
    EXPECT_NEAR(w.dissipation, 62.5e3 * norm, 1e-10);
    EXPECT_NEAR(w.thermodynamic, 37.5 + 62.5e3 * norm, 1e-10);
    // dPhi = MCC (M^2 + eta^2) / (2 M^2) = 0.625 MCC.
    EXPECT_NEAR(w.dissipation / w.modified_cam_clay, 0.625, 1e-14);
}

TEST(WorkEquations, ModifiedCamClayAndThermodynamicFormCoincideAtCriticalState) {
    // eta = M and d eps_v^p = 0: p'_c = 2 p', dPsi2 = 0, dPhi = p' M d eps_q^p = MCC = CC.
    for (double m : {0.687, 1.0, 1.4}) {
        const double p = 5e5, q = m * p, deq = 3e-4;
        const WorkTerms w = work_increment(p, q, {0.0, deq}, {0.0, deq}, m);
        EXPECT_NEAR(w.free_energy, 0.0, 1e-12);
        EXPECT_NEAR(w.dissipation / w.modified_cam_clay, 1.0, 1e-14);
        EXPECT_NEAR(w.thermodynamic / w.modified_cam_clay, 1.0, 1e-14);
        EXPECT_NEAR(w.cam_clay / w.modified_cam_clay, 1.0, 1e-14);
        EXPECT_NEAR(w.plastic / w.cam_clay, 1.0, 1e-14);  // q d eps_q^p = M p' d eps_q^p
    }
}

TEST(StrainSplit, ElasticIncrementsByHand) {
    // kappa d p' / ((1 + e) p') = 0.008 * 1e3 / (1.6 * 1e5) = 5e-5; d q / (3 G) = 3e3 / 3e8.
    const StrainIncrement e = elastic_strain_increment(1e5, 0.6, 1e3, 3e3, {1e8, 0.008});
    EXPECT_NEAR(e.volumetric, 5e-5, 1e-18);
    EXPECT_NEAR(e.deviatoric, 1e-5, 1e-18);
}

TEST(StrainSplit, PathBuiltFromTheElasticLawIsPurelyElastic) {
    // Strains integrated from eqs 21-22 at the midpoints of each increment: no plastic part,
    // so every plastic work equation is zero while the input work is not.
    const ElasticParameters elastic{1.5e8, 0.007};
    std::vector<double> p, q, e, eps_v, eps_q;
    for (int i = 0; i <= 10; ++i) {
        p.push_back(1e5 + 1e3 * i);
        q.push_back(3e3 * i);
        e.push_back(0.6 - 1e-4 * i);
    }
    eps_v.push_back(0.0);
    eps_q.push_back(0.0);
    for (int i = 1; i <= 10; ++i) {
        const StrainIncrement d =
            elastic_strain_increment(0.5 * (p[i] + p[i - 1]), 0.5 * (e[i] + e[i - 1]),
                                     p[i] - p[i - 1], q[i] - q[i - 1], elastic);
        eps_v.push_back(eps_v.back() + d.volumetric);
        eps_q.push_back(eps_q.back() + d.deviatoric);
    }
    const auto increments = split_path({p, q, e, eps_v, eps_q, {}}, elastic);
    ASSERT_EQ(increments.size(), 10u);
    for (const PathIncrement& inc : increments) {
        EXPECT_NEAR(inc.plastic.volumetric, 0.0, 1e-18);
        EXPECT_NEAR(inc.plastic.deviatoric, 0.0, 1e-18);
    }
    const auto work = cumulative_work(increments, 1.2);
    ASSERT_EQ(work.size(), 11u);
    EXPECT_NEAR(work.back().modified_cam_clay, 0.0, 1e-9);
    EXPECT_NEAR(work.back().thermodynamic, 0.0, 1e-9);
    EXPECT_GT(work.back().input, 0.0);
}

TEST(WorkEquations, CumulativeWorkAtCriticalStateTimesVolume) {
    // p' = 100 kPa, q = 120 kPa (eta = M = 1.2), V = 2e-3 m^3, eps_q += 0.01 per sample,
    // eps_v constant: each increment is plastic and books 1.2e5 * 0.01 * 2e-3 = 2.4 J.
    const std::vector<double> p(4, 1e5), q(4, 1.2e5), e(4, 0.6), eps_v(4, 0.002),
        eps_q{0.0, 0.01, 0.02, 0.03}, volume(4, 2e-3);
    const auto increments = split_path({p, q, e, eps_v, eps_q, volume}, {1e8, 0.005});
    const auto work = cumulative_work(increments, 1.2);
    ASSERT_EQ(work.size(), 4u);
    EXPECT_EQ(work[0].input, 0.0);
    const WorkTerms& end = work.back();
    for (double total :
         {end.input, end.distortional, end.plastic, end.cam_clay, end.cam_clay_total_shear,
          end.modified_cam_clay, end.dissipation, end.thermodynamic})
        EXPECT_NEAR(total, 7.2, 1e-12);
    EXPECT_NEAR(end.volumetric, 0.0, 1e-15);
    EXPECT_NEAR(end.free_energy, 0.0, 1e-15);
    EXPECT_NEAR(work[2].modified_cam_clay, 4.8, 1e-12);
}

TEST(PlasticDilatancy, RatioFlowRuleAndDissipationRate) {
    const double d = plastic_dilatancy({6e-4, 1.5e-3});
    EXPECT_NEAR(d, 0.4, 1e-15);
    EXPECT_NEAR(cam_clay_flow_rule(0.6, 1.2), 0.6, 1e-15);
    EXPECT_NEAR(plastic_dissipation_rate(d, 0.6), 1.0, 1e-15);
    EXPECT_TRUE(std::isnan(plastic_dilatancy({1e-4, 0.0})));
}

TEST(PlasticDilatancy, SeriesSmoothsThePlasticIncrements) {
    // Plastic d eps_v = 0, 0, 3e-3, 0, 0 with d eps_q^p = 1e-3 throughout: raw D^p = 0, 0, 3,
    // 0, 0; a 3-sample moving average gives d eps_v^p = 0, 1e-3, 1e-3, 1e-3, 0, so D^p = 0, 1,
    // 1, 1, 0.
    std::vector<PathIncrement> increments(5);
    for (std::size_t i = 0; i < increments.size(); ++i) {
        increments[i].mean_stress = 1e5;
        increments[i].deviator_stress = 5e4;
        increments[i].plastic = {i == 2 ? 3e-3 : 0.0, 1e-3};
    }
    const auto raw = dilatancy_series(increments, 1.2, 0);
    EXPECT_NEAR(raw[2].dilatancy, 3.0, 1e-12);
    const auto smoothed = dilatancy_series(increments, 1.2, 1);
    const double expected[5] = {0, 1, 1, 1, 0};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_NEAR(smoothed[i].dilatancy, expected[i], 1e-12);
        EXPECT_NEAR(smoothed[i].stress_ratio, 0.5, 1e-15);
        EXPECT_NEAR(smoothed[i].flow_rule, 0.7, 1e-15);
        EXPECT_NEAR(smoothed[i].dissipation_rate, expected[i] + 0.5, 1e-12);
    }
}

}  // namespace
}  // namespace grainlab::analysis
