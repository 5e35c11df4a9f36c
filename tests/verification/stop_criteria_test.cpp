// Issue 5: the stop criteria and triaxial extension through the binary, on 300 spheres in
// the periodic cell at 100 kPa. A step limit that comes first leaves the stage not converged
// and its peak results not valid, said in summary.json and on the console. Extension: the axial stress falls below the confining one
// (q < 0, eps_a < 0) and the summary reads the test in the sense it is driven. Peak drop: a
// dense sample stops once q has fallen by the given fraction below its peak. Steady state:
// a looser sample stops once the stress ratio and the volume are flat over the window,
// which the test recomputes from the CSV rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grainlab/analysis/linear_fit.hpp"
#include "support/scenario_run.hpp"
#include "support/scenario_text.hpp"
#include "support/series_csv.hpp"

namespace {

using json = nlohmann::json;
using grainlab::testing::SeriesCsv;

const std::string cell_sample =
    grainlab::testing::soft_sand_scenario_head() + grainlab::testing::periodic_sand_gas("12 mm", 300);

std::string consolidate(double mu_prep) { return grainlab::testing::consolidation_stage(mu_prep); }

// A drained test at 100 kPa and 4 /s (inertia number about 8e-4); `loading` and `stop` are
// the extra lines of [stages.loading] and [stages.stop].
std::string drained(const std::string& loading, const std::string& stop) {
    return grainlab::testing::drained_shear_stage("axial_strain_rate = \"4 /s\"\n" + loading, stop);
}

// The deviator the stop criteria and the stage's results read: q = szz - (sxx + syy) / 2,
// signed (the CSV's q column is the invariant of paper 002, eq 10, never negative).
std::vector<double> axial_deviator(const SeriesCsv& rows) {
    std::vector<double> q;
    for (std::size_t k = 0; k < rows.rows(); ++k)
        q.push_back(rows.at(k, "szz") - 0.5 * (rows.at(k, "sxx") + rows.at(k, "syy")));
    return q;
}

// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
    return grainlab::analysis::fit_line(x, y).slope;
}

class StopCriteria : public grainlab::testing::ScenarioRunTest {
  protected:
    // Runs the scenario; returns the rows of its shear stage and keeps that stage's results.
    SeriesCsv run(const std::string& name, const std::string& scenario) {
        results = run_scenario(name, scenario).at("stages").at(1).at("results");
        return SeriesCsv(dir_ / name / "shear.csv");
    }

    json results;
};

TEST_F(StopCriteria, ExtensionLowersTheAxialStress) {
    const auto rows = run("extension", cell_sample + consolidate(0.1) +
                                           drained("extension = true\n", "axial_strain = 0.05\n"));
    EXPECT_EQ(results.at("stopped_by"), "axial_strain");
    const auto axial = rows.change("eps_z");
    EXPECT_NEAR(axial.back(), -0.05, 0.002);  // stretched, to the row that passed 5%
    EXPECT_NEAR(results.at("axial_strain").get<double>(), axial.back(), 1e-12);
    for (std::size_t k = 1; k < rows.rows(); ++k) {
        EXPECT_LT(axial[k], axial[k - 1]);  // the axial strain falls at every row
        for (const char* lateral : {"sxx", "syy"})
            EXPECT_NEAR(rows.at(k, lateral) / 1e5, 1.0, 0.01) << lateral << " row " << k;
    }
    // The axial stress is the minor one: q < 0, well below the confining stress at the end.
    const std::vector<double> q = axial_deviator(rows);
    EXPECT_LT(q.back(), -0.3e5);
    EXPECT_LT(rows.back("szz"), 0.7e5);
    // Read in the sense it is driven: the peak is the most negative q, phi_peak from
    // sigma_lateral / sigma_axial, and no compression-only parameters.
    const double q_min = *std::min_element(q.begin(), q.end());
    EXPECT_DOUBLE_EQ(results.at("q_peak_Pa").get<double>(), q_min);
    EXPECT_LT(results.at("axial_strain_at_peak").get<double>(), 0.0);
    double ratio = 0.0;
    for (std::size_t k = 0; k < rows.rows(); ++k)
        ratio = std::max(ratio, 0.5 * (rows.at(k, "sxx") + rows.at(k, "syy")) / rows.at(k, "szz"));
    EXPECT_NEAR(std::sin(results.at("phi_peak_deg").get<double>() * M_PI / 180.0),
                (ratio - 1.0) / (ratio + 1.0), 1e-9);
    EXPECT_FALSE(results.contains("E50_Pa"));
    EXPECT_FALSE(results.contains("psi_dilatancy_deg"));
    EXPECT_LT(std::abs(rows.stage_energy_error_rel()), 1e-5);
}

TEST_F(StopCriteria, AStepLimitBeforeTheStopCriterionIsReportedAsNotConverged) {
    // 3,000 steps at 4 /s reach about 0.5 % of the 15 % asked for: q is still rising.
    std::string scenario = cell_sample + consolidate(0.1) + drained("", "axial_strain = 0.15\n");
    scenario.replace(scenario.find("steps = 400000"), 14, "steps = 3000");
    run("short", scenario);
    EXPECT_EQ(results.at("stopped_by"), "steps");
    EXPECT_EQ(results.at("converged"), false);
    const std::string why = results.at("convergence");
    EXPECT_NE(why.find("stopped by its step limit (3000 steps)"), std::string::npos) << why;
    EXPECT_NE(why.find("before its stop criterion (axial_strain = 0.15)"), std::string::npos) << why;
    for (const char* key : {"phi_peak_deg", "E50_Pa", "q_peak_Pa"})
        EXPECT_EQ(results.at("validity").at(key).get<std::string>().rfind("not valid: no peak", 0), 0u)
            << key;
    const std::string log = slurp(dir_ / "short.log");
    EXPECT_NE(log.find("warning: stage 'shear' did not converge: stopped by its step limit"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("warning: stage 'shear': phi_peak_deg is not valid: no peak"),
              std::string::npos);
}

TEST_F(StopCriteria, PeakDropStopsADenseSampleAfterItsPeak) {
    const double drop = 0.1;
    const auto rows = run("peak", cell_sample + consolidate(0.0) +
                                      drained("", "peak_drop = 0.1\naxial_strain = 0.3\n"));
    EXPECT_EQ(results.at("stopped_by"), "peak_drop");
    const std::vector<double> q = axial_deviator(rows);
    const auto peak = std::max_element(q.begin(), q.end());
    const std::size_t peak_row = static_cast<std::size_t>(peak - q.begin());
    EXPECT_LT(peak_row + 1, rows.rows());  // the peak comes before the end
    EXPECT_GT(*peak, 0.5e5);               // a real peak, not the noise of the start
    EXPECT_LE(q.back(), (1.0 - drop) * *peak * (1.0 + 1e-12));
    // It stopped at the first row that had fallen that far: none before it had.
    for (std::size_t k = peak_row; k + 1 < rows.rows(); ++k) EXPECT_GT(q[k], (1.0 - drop) * *peak);
    EXPECT_LT(rows.change("eps_z").back(), 0.3);  // before the strain limit
    EXPECT_LT(std::abs(rows.stage_energy_error_rel()), 1e-5);
}

TEST_F(StopCriteria, SteadyStateStopsWhenStressRatioAndVolumeAreFlat) {
    // The mechanism, not the sample's critical state: over a window of 10 % of axial strain
    // the fitted eta may change by 0.1 and |d eps_v / d eps_a| be 0.1. The defaults (0.02
    // each) are met by 300 grains or not depending on the round-off: with them this sample
    // stopped at 43.7 % with one build and not before 60 % with another whose trajectory
    // differs in the last digits (q/p swings between 0.63 and 0.86 row to row). With 0.1 it
    // stopped between 17 % and 32 % in four runs whose step differed by 1e-7 relative.
    const double window = 0.1, max_eta_change = 0.1, max_dilatancy_rate = 0.1;
    const auto rows =
        run("steady", cell_sample + consolidate(0.3) +
                          drained("", "steady_state = true\nsteady_window = 0.1\n"
                                      "steady_stress_ratio_change = 0.1\n"
                                      "steady_dilatancy_rate = 0.1\naxial_strain = 0.6\n"));
    EXPECT_EQ(results.at("stopped_by"), "steady_state");
    const std::vector<double> axial = rows.change("eps_z"), volume = rows.change("eps_v");
    EXPECT_GE(axial.back(), window);
    EXPECT_LT(axial.back(), 0.6);
    const std::vector<double> q = axial_deviator(rows);
    std::vector<double> x, eta, v;
    for (std::size_t k = 0; k < rows.rows(); ++k) {
        if (axial[k] < axial.back() - window) continue;
        x.push_back(axial[k]);
        eta.push_back(q[k] / rows.at(k, "p"));
        v.push_back(volume[k]);
    }
    ASSERT_GT(x.size(), 10u);
    // The CSV holds the rows' values to the last digit, so the refit agrees with the run's.
    EXPECT_LE(std::abs(slope(x, eta) * window), max_eta_change * (1.0 + 1e-9));
    EXPECT_LE(std::abs(slope(x, v)), max_dilatancy_rate * (1.0 + 1e-9));
    // The summary reports the critical state it stopped at: M_cs the mean eta of the window.
    double mean_eta = 0.0;
    for (double e : eta) mean_eta += e / static_cast<double>(eta.size());
    EXPECT_NEAR(results.at("M_cs").get<double>(), mean_eta, 1e-9);
    EXPECT_TRUE(results.contains("phi_cs_deg"));
    EXPECT_LT(std::abs(rows.stage_energy_error_rel()), 1e-5);
}

}  // namespace
