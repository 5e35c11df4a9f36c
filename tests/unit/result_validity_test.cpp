// Whether a stage's results are what their names say (lab/result_validity.hpp), on synthetic
// drained compressions at sigma3 = 100 kPa: a curve that peaks and softens by 10 % (its peak
// and everything read at it valid), the same curve cut short while still hardening by a step
// limit before its stop strain (the peak, E50, nu50 and psi "not valid", the stage not
// converged, the reason naming the criterion and the strain reached), the hardening curve
// stopped by its stop strain (valid: the largest by the stop strain is what the test defines),
// a negative nu50 (not valid whatever the peak), and a growth that fell short.
#include "grainlab/lab/result_validity.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "grainlab/lab/stage_results.hpp"

namespace grainlab::lab {
namespace {

using json = nlohmann::ordered_json;

io::SeriesRow row(double e_a, double e_r, double q) {
    io::SeriesRow r;
    r.observation.has_stress = true;
    r.observation.strain.normal = {e_r, e_r, e_a};
    const double s3 = 1e5;
    r.observation.stress = {s3, 0, 0, 0, s3, 0, 0, 0, s3 + q};
    r.observation.void_ratio = 0.6;
    return r;
}

// q rises as 2e7 eps_a to 200 kPa at eps_a = 1 %, then (with `softening`) falls linearly to
// 180 kPa at 5 %; nu = `poisson` before the peak, dilation after it.
std::vector<io::SeriesRow> compression(int rows, bool softening, double poisson = 0.25) {
    std::vector<io::SeriesRow> out;
    for (int i = 0; i <= rows; ++i) {
        const double e = 0.0005 * i;
        const double q = e <= 0.01 ? 2e7 * e : softening ? 2e5 - 5e5 * (e - 0.01) : 2e5 + 1e5 * (e - 0.01);
        const double e_r = e <= 0.01 ? -poisson * e : -poisson * 0.01 - 0.8 * (e - 0.01);
        out.push_back(row(e, e_r, q));
    }
    return out;
}

io::Stage drained_to(double stop_strain) {
    io::Stage s;
    s.name = "shear";
    s.protocol = io::Protocol::drained_triaxial;
    s.loading = io::ProtocolLoading{};
    s.stop.axial_strain = stop_strain;
    return s;
}

json results_of(const std::vector<io::SeriesRow>& rows, const std::string& stopped_by) {
    json r = stage_results(io::Protocol::drained_triaxial, rows);
    r["stopped_by"] = stopped_by;
    r["protocol_steps"] = 1000;
    r["axial_strain"] = rows.back().observation.strain.normal.z;
    return r;
}

TEST(ResultValidity, APeakFollowedBySofteningIsValid) {
    const auto rows = compression(100, true);  // to 5 %
    const json r = results_of(rows, "steps");
    const ResultValidity v = result_validity(drained_to(0.15), r, rows);
    for (const char* key : {"q_peak_Pa", "phi_peak_deg", "E50_Pa", "nu50", "psi_dilatancy_deg"})
        EXPECT_EQ(v.validity.at(key), "valid") << key;
    EXPECT_FALSE(v.converged);  // the step limit came before 15 %, yet the peak is one
    EXPECT_NE(v.convergence.find("axial_strain = 0.15"), std::string::npos) << v.convergence;
}

TEST(ResultValidity, AHardeningCurveCutShortHasNoPeak) {
    const auto rows = compression(21, false);  // to 1.05 %, still rising
    const json r = results_of(rows, "steps");
    const ResultValidity v = result_validity(drained_to(0.15), r, rows);
    EXPECT_FALSE(v.converged);
    EXPECT_NE(v.convergence.find("step limit (1000 steps) at an axial strain of 1.05 %"),
              std::string::npos)
        << v.convergence;
    for (const char* key : {"q_peak_Pa", "phi_peak_deg", "E50_Pa", "nu50"}) {
        const std::string verdict = v.validity.at(key);
        EXPECT_EQ(verdict.rfind("not valid: no peak", 0), 0u) << key << ": " << verdict;
    }
    const auto lines = v.warnings("shear");
    EXPECT_GE(lines.size(), 5u);
    EXPECT_EQ(lines.front().rfind("stage 'shear' did not converge: stopped by its step limit", 0), 0u)
        << lines.front();
    json with = r;
    add_validity(with, v);
    EXPECT_EQ(with.at("converged"), false);
    EXPECT_EQ(with.at("convergence"), v.convergence);
    EXPECT_EQ(with.at("validity").at("E50_Pa"), v.validity.at("E50_Pa"));
}

TEST(ResultValidity, TheLargestByTheStopStrainIsValid) {
    const auto rows = compression(40, false);  // hardening to 2 %, the stop strain
    const json r = results_of(rows, "axial_strain");
    const ResultValidity v = result_validity(drained_to(0.02), r, rows);
    EXPECT_TRUE(v.converged);
    EXPECT_EQ(v.validity.at("phi_peak_deg"), "valid");
    EXPECT_EQ(v.validity.at("E50_Pa"), "valid");
    json with = r;
    add_validity(with, v);
    EXPECT_EQ(with.at("converged"), true);
    EXPECT_FALSE(with.contains("convergence"));
    EXPECT_TRUE(v.warnings("shear").empty());
}

TEST(ResultValidity, ANegativePoissonRatioIsNotValid) {
    const auto rows = compression(100, true, -0.9);
    const json r = results_of(rows, "axial_strain");
    ASSERT_LT(r.at("nu50").get<double>(), 0.0);
    const ResultValidity v = result_validity(drained_to(0.05), r, rows);
    const std::string verdict = v.validity.at("nu50");
    EXPECT_EQ(verdict.rfind("not valid: -0.9 lies outside [0, 0.5]", 0), 0u) << verdict;
    EXPECT_EQ(v.validity.at("E50_Pa"), "valid");
}

TEST(ResultValidity, AGrowthThatFellShortHasNotConverged) {
    io::Stage s;
    s.name = "grow";
    s.grow = io::Growth{};
    const json r = {{"growth_complete", false}, {"growth_shortfall", 0.25}};
    const ResultValidity v = result_validity(s, r, {});
    EXPECT_FALSE(v.converged);
    EXPECT_NE(v.convergence.find("by up to 25 %"), std::string::npos) << v.convergence;
    EXPECT_TRUE(v.validity.empty());
}

}  // namespace
}  // namespace grainlab::lab
