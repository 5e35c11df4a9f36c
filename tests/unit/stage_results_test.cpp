// The results of a stage in summary.json, extracted from synthetic rows with known answers:
// a triaxial test (E50, E_initial, nu50, q_peak, phi_peak, psi, the rates of dilation, phi_cs,
// M_cs, strains counted from the stage's first row), an oedometer (K0), a shear probe (G), an
// isotropic probe (kappa), the stage's share of the energy ledger, and what is left out where
// it does not apply.
#include "grainlab/lab/stage_results.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace grainlab::lab {
namespace {

using json = nlohmann::ordered_json;
using io::Protocol;

double degrees_of_asin(double s) { return std::asin(s) * 180.0 / std::numbers::pi; }

// A row with an axisymmetric state: axial strain e_a, radial strain e_r (on top of an offset
// the sample carries from earlier stages), radial stress s3 and deviator q.
io::SeriesRow row(double e_a, double e_r, double s3, double q, double void_ratio = 0.6) {
    const double offset = 0.03;
    io::SeriesRow r;
    r.observation.has_stress = true;
    r.observation.strain.normal = {offset + e_r, offset + e_r, offset + e_a};
    r.observation.stress = {s3, 0, 0, 0, s3, 0, 0, 0, s3 + q};
    r.observation.void_ratio = void_ratio;
    return r;
}

// Drained compression at sigma3 = 100 kPa, eps_a from 0 to 0.2 in steps of 0.001:
// - eps_a <= 0.01: q = 2e7 eps_a, eps_r = -0.25 eps_a (E50 = 20 MPa, nu50 = 0.25);
// - then q = 200 kPa (sigma1/sigma3 = 3: phi_peak = 30 deg); up to 0.1 eps_v falls at
//   d eps_v / d eps_a = -0.5 (sin psi = 0.5 / 2.5), then stays (steady state, M = 1.2,
//   phi_cs = 30 deg).
std::vector<io::SeriesRow> triaxial_rows() {
    std::vector<io::SeriesRow> rows;
    double eps_v = 0.0;
    for (int i = 0; i <= 200; ++i) {
        const double e = 0.001 * i;
        const double q = i <= 10 ? 2e7 * e : 2e5;
        if (i > 0) eps_v += i <= 10 ? 0.0005 : i <= 100 ? -0.0005 : 0.0;
        rows.push_back(row(e, 0.5 * (eps_v - e), 1e5, q));
    }
    return rows;
}

TEST(StageResults, TriaxialParametersFromTheStageRows) {
    const auto rows = triaxial_rows();
    const json r = stage_results(Protocol::drained_triaxial, rows);
    EXPECT_NEAR(r.at("E50_Pa").get<double>(), 2e7, 1e-6 * 2e7);
    EXPECT_NEAR(r.at("nu50").get<double>(), 0.25, 1e-9);
    EXPECT_DOUBLE_EQ(r.at("q_peak_Pa").get<double>(), 2e5);
    EXPECT_NEAR(r.at("axial_strain_at_peak").get<double>(), 0.01, 1e-12);
    EXPECT_NEAR(r.at("phi_peak_deg").get<double>(), 30.0, 1e-9);
    EXPECT_NEAR(r.at("psi_dilatancy_deg").get<double>(), degrees_of_asin(0.2), 1e-6);
    // Over the first half of the strain to the peak (0.5 %): the linear branch's 20 MPa.
    EXPECT_NEAR(r.at("E_initial_Pa").get<double>(), 2e7, 1e-9 * 2e7);
    // Paper 003's rates of dilation, -d eps_v / d eps_a over five rows: 0 at the peak (the
    // turn from +0.5 to -0.5 in the middle of the window), 0.5 at most, 0 at the end.
    EXPECT_NEAR(r.at("dilation_rate_at_peak").get<double>(), 0.0, 1e-9);
    EXPECT_NEAR(r.at("dilation_rate_max").get<double>(), 0.5, 1e-9);
    EXPECT_NEAR(r.at("dilation_rate_end").get<double>(), 0.0, 1e-9);
    EXPECT_NEAR(r.at("M_cs").get<double>(), 1.2, 1e-9);
    EXPECT_NEAR(r.at("phi_cs_deg").get<double>(), 30.0, 1e-6);
    EXPECT_DOUBLE_EQ(r.at("void_ratio_initial").get<double>(), 0.6);
    EXPECT_DOUBLE_EQ(r.at("void_ratio_final").get<double>(), 0.6);
    EXPECT_FALSE(r.contains("K0"));
    EXPECT_FALSE(r.contains("G_Pa"));
}

TEST(StageResults, NoCriticalStateBeforeSteadyState) {
    auto rows = triaxial_rows();
    rows.resize(90);  // still dilating at the end
    const json r = stage_results(Protocol::drained_triaxial, rows);
    EXPECT_TRUE(r.contains("phi_peak_deg"));
    EXPECT_FALSE(r.contains("phi_cs_deg"));
    EXPECT_FALSE(r.contains("M_cs"));
}

// Drained extension at a lateral 100 kPa: the axial stress falls to 50 kPa by eps_a = -0.01
// (sigma_lateral / sigma_axial = 2: sin phi_peak = 1/3), then stays (steady state at
// M_e = 50 / 83.33 = 0.6, sin phi_cs = 3 M / (6 - M) = 1/3 as well).
TEST(StageResults, ExtensionIsReadInTheSenseItIsDriven) {
    std::vector<io::SeriesRow> rows;
    for (int i = 0; i <= 200; ++i) {
        const double stretch = 0.001 * i;
        const double drop = i <= 10 ? 5e6 * stretch : 5e4;
        rows.push_back(row(-stretch, 0.5 * stretch, 1e5, -drop));
    }
    ResultsReading extension;
    extension.sense = AxialSense::extension;
    const json r = stage_results(Protocol::drained_triaxial, rows, extension);
    EXPECT_DOUBLE_EQ(r.at("q_peak_Pa").get<double>(), -5e4);
    EXPECT_NEAR(r.at("axial_strain_at_peak").get<double>(), -0.01, 1e-12);
    EXPECT_NEAR(r.at("phi_peak_deg").get<double>(), degrees_of_asin(1.0 / 3.0), 1e-9);
    EXPECT_NEAR(r.at("M_cs").get<double>(), 0.6, 1e-9);
    EXPECT_NEAR(r.at("phi_cs_deg").get<double>(), degrees_of_asin(1.0 / 3.0), 1e-6);
    EXPECT_FALSE(r.contains("E50_Pa"));  // of compression
    EXPECT_FALSE(r.contains("E_initial_Pa"));
    EXPECT_FALSE(r.contains("psi_dilatancy_deg"));
    EXPECT_FALSE(r.contains("dilation_rate_max"));
}

// The stage's own steady-state criteria decide: still dilating at d eps_v / d eps_a = -0.5
// is "steady" for a stage that allows 0.6.
TEST(StageResults, TheStagesSteadyStateCriteriaDecidePhiCs) {
    auto rows = triaxial_rows();
    rows.resize(90);
    ResultsReading reading;
    reading.steady_state.max_dilatancy_rate = 0.6;
    const json r = stage_results(Protocol::drained_triaxial, rows, reading);
    EXPECT_NEAR(r.at("M_cs").get<double>(), 1.2, 1e-9);
}

TEST(StageResults, UndrainedHasNoDilatancyAngle) {
    const json r = stage_results(Protocol::undrained_triaxial, triaxial_rows());
    EXPECT_TRUE(r.contains("phi_peak_deg"));
    EXPECT_TRUE(r.contains("E_initial_Pa"));  // the undrained modulus
    EXPECT_FALSE(r.contains("psi_dilatancy_deg"));
    EXPECT_FALSE(r.contains("dilation_rate_at_peak"));
}

TEST(StageResults, GenericStagesShearOnlyWhenTheyStrainDeviatorically) {
    EXPECT_TRUE(stage_results(Protocol::generic, triaxial_rows()).contains("E50_Pa"));
    // An isotropic compression to 2 % in every direction, with a servo's drift of 0.2 % in
    // eps_q: no shear.
    std::vector<io::SeriesRow> isotropic;
    for (int i = 0; i < 10; ++i)
        isotropic.push_back(row(2e-3 * i + 3e-4 * i, 2e-3 * i, 1e5, 1e3 * i));
    const json r = stage_results(Protocol::generic, isotropic);
    EXPECT_FALSE(r.contains("E50_Pa"));
    EXPECT_FALSE(r.contains("phi_peak_deg"));
    EXPECT_TRUE(r.contains("void_ratio_final"));
    // Nor does a consolidation or an isotropic stage, however far it strains.
    EXPECT_FALSE(stage_results(Protocol::consolidation, triaxial_rows()).contains("E50_Pa"));
    EXPECT_FALSE(stage_results(Protocol::isotropic, triaxial_rows()).contains("E50_Pa"));
}

TEST(StageResults, OedometerK0SkipsTheSeating) {
    std::vector<io::SeriesRow> rows;
    for (int i = 1; i <= 100; ++i) {
        const double sv = 1e4 * i;                         // to 1 MPa
        const double sh = sv < 1e5 ? 0.9 * sv : 0.5 * sv;  // seating below a tenth of the top
        rows.push_back(row(1e-4 * i, 0.0, sh, sv - sh));
    }
    const json r = stage_results(Protocol::oedometer, rows);
    EXPECT_NEAR(r.at("K0").get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(r.at("phi_K0_deg").get<double>(), 30.0, 1e-9);  // Jaky: sin phi = 1 - K0
    EXPECT_FALSE(r.contains("E50_Pa"));
}

TEST(StageResults, ShearProbeModulus) {
    // eps_z = e, eps_x = eps_y = -e/2: eps_q = e; q = 3 G eps_q with G = 50 MPa, about an
    // isotropic 100 kPa.
    std::vector<io::SeriesRow> rows;
    for (int i = 0; i <= 10; ++i) {
        const double e = 1e-6 * i;
        rows.push_back(row(e, -0.5 * e, 1e5, 3.0 * 5e7 * e));
    }
    const json r = stage_results(Protocol::shear_probe, rows);
    EXPECT_NEAR(r.at("G_Pa").get<double>(), 5e7, 1e-6 * 5e7);
    // A probe that has not moved gives no modulus.
    rows.resize(1);
    EXPECT_FALSE(stage_results(Protocol::shear_probe, rows).contains("G_Pa"));
}

TEST(StageResults, IsotropicProbeSwellingIndex) {
    // Loading to 200 kPa, then unloading along e = 0.7 - 0.01 ln p'.
    std::vector<io::SeriesRow> rows;
    for (int i = 1; i <= 4; ++i) rows.push_back(row(0, 0, 5e4 * i, 0.0, 0.8 - 0.01 * i));
    for (int i = 1; i <= 5; ++i) {
        const double p = 2e5 - 2e4 * i;
        rows.push_back(row(0, 0, p, 0.0, 0.7 - 0.01 * std::log(p)));
    }
    rows[3].observation.void_ratio = 0.7 - 0.01 * std::log(2e5);  // the top of both
    const json r = stage_results(Protocol::isotropic_probe, rows);
    EXPECT_NEAR(r.at("kappa").get<double>(), 0.01, 1e-9);
}

TEST(StageResults, EnergyIsTheStageShareOfTheLedger) {
    auto rows = triaxial_rows();
    rows.front().ledger.W_boundary = 1.0;
    rows.front().ledger.E_friction = 1.0;  // closed at the start
    rows.back().ledger.W_boundary = 3.0;
    rows.back().ledger.E_friction = 2.98;  // 0.02 J unaccounted for in the stage
    const json e = stage_results(Protocol::drained_triaxial, rows).at("energy");
    EXPECT_DOUBLE_EQ(e.at("ledger").at("W_boundary").get<double>(), 3.0);
    EXPECT_NEAR(e.at("ledger").at("energy_error").get<double>(), 0.02, 1e-12);
    EXPECT_DOUBLE_EQ(e.at("W_boundary_stage").get<double>(), 2.0);
    EXPECT_NEAR(e.at("energy_error_stage").get<double>(), 0.02, 1e-12);
    EXPECT_NEAR(e.at("energy_error_rel").get<double>(), 0.01, 1e-12);
    // No boundary work in the stage: the error is judged against the largest change of
    // another term (here the friction, 0.98 J).
    rows.back().ledger.W_boundary = 1.0;
    rows.back().ledger.E_friction = 1.98;
    EXPECT_NEAR(stage_results(Protocol::drained_triaxial, rows)
                    .at("energy")
                    .at("energy_error_rel")
                    .get<double>(),
                -1.0, 1e-12);
    // Nothing changed in the stage: no ratio (rather than a sentinel).
    rows.back().ledger = rows.front().ledger;
    EXPECT_FALSE(
        stage_results(Protocol::drained_triaxial, rows).at("energy").contains("energy_error_rel"));
}

TEST(StageResults, WithoutAVolumeOnlyTheEnergy) {
    std::vector<io::SeriesRow> rows(3);
    const json r = stage_results(Protocol::drained_triaxial, rows);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_TRUE(r.contains("energy"));
}

TEST(StageResults, MergeKeepsWhatTheStageReportedFirst) {
    json results = {{"void_ratio", 0.7}, {"K0", "kept"}};
    merge_results(results, {{"K0", 0.5}, {"void_ratio_final", 0.6}});
    EXPECT_EQ(results.at("K0"), "kept");
    EXPECT_EQ(results.at("void_ratio").get<double>(), 0.7);
    EXPECT_EQ(results.at("void_ratio_final").get<double>(), 0.6);
}

}  // namespace
}  // namespace grainlab::lab
