// Issue 5, tests 1-3: laboratory protocols through the binary on samples of a few hundred
// spheres. Drained triaxial compression: a dense sample (mu_prep = 0) contracts, then
// dilates; a loose one (mu_prep = 0.3) contracts; the confining stress holds within 1% and
// the stage's energy balance closes within 1e-5 of its boundary work. The oedometer keeps
// the lateral strain at zero exactly; the undrained test keeps the volume within 1e-6. A
// cube of servo walls runs the drained test too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/scenario_run.hpp"
#include "support/scenario_text.hpp"
#include "support/series_csv.hpp"

namespace {

using json = nlohmann::json;
using grainlab::testing::SeriesCsv;

const std::string materials = grainlab::testing::soft_sand_scenario_head();

const std::string cell = grainlab::testing::periodic_sand_gas("14 mm", 500);

std::string consolidate(double mu_prep) { return grainlab::testing::consolidation_stage(mu_prep); }

// An axial test along z at `rate` (4 /s: inertia number about 8e-4 at 100 kPa) to `strain`.
std::string axial(const std::string& protocol, double strain, const std::string& rate = "4 /s") {
    return "\n[[stages]]\nname = \"shear\"\nprotocol = \"" + protocol +
           "\"\nsteps = 400000\noutput_interval = 500\n[stages.loading]\n" +
           (protocol == "drained_triaxial" ? "confining = \"100 kPa\"\n" : "") +
           "axial_strain_rate = \"" + rate + "\"\n[stages.stop]\naxial_strain = " + std::to_string(strain) +
           "\n";
}

class Protocols : public grainlab::testing::ScenarioRunTest {
  protected:
    // Runs the scenario; returns the rows of its shear stage.
    SeriesCsv run(const std::string& name, const std::string& scenario) {
        summary = run_scenario(name, scenario);
        return SeriesCsv(dir_ / name / "shear.csv");
    }

    json summary;
};

TEST_F(Protocols, DenseSampleContractsThenDilatesLooseOneContracts) {
    const auto dense = run("dense", materials + cell + consolidate(0.0) + axial("drained_triaxial", 0.1));
    const auto loose = run("loose", materials + cell + consolidate(0.3) + axial("drained_triaxial", 0.1));
    for (const auto* rows : {&dense, &loose}) {
        for (std::size_t k = 1; k < rows->rows(); ++k)
            for (const char* axis : {"sxx", "syy"})
                EXPECT_NEAR(rows->at(k, axis) / 1e5, 1.0, 0.01) << axis << " row " << k;
        EXPECT_LT(std::abs(rows->stage_energy_error_rel()), 1e-5);
        EXPECT_GT(rows->back("q"), 0.5 * 1e5);  // a deviator built up
    }
    // Volumetric strain since the start of the shear (contraction positive).
    const auto vd = dense.change("eps_v"), vl = loose.change("eps_v");
    const double dense_max = *std::max_element(vd.begin(), vd.end());
    EXPECT_GT(dense_max, 0.0);               // initial contraction
    EXPECT_LT(vd.back(), dense_max - 0.01);  // then dilation by more than 1%
    EXPECT_LT(vd.back(), 0.0);               // net dilation
    EXPECT_GT(vl.back(), 0.0);               // the loose sample ends contracted
    EXPECT_GT(vl.back(), vd.back() + 0.01);
}

TEST_F(Protocols, OedometerKeepsLateralStrainAtZero) {
    const auto rows = run("oedometer", materials + cell + consolidate(0.1) + axial("oedometer", 0.03));
    for (std::size_t k = 0; k < rows.rows(); ++k) {
        EXPECT_EQ(rows.at(k, "eps_x"), rows.front("eps_x"));  // to the last bit
        EXPECT_EQ(rows.at(k, "eps_y"), rows.front("eps_y"));
    }
    EXPECT_GT(rows.back("szz"), rows.back("sxx"));  // K0 < 1 in loading
    EXPECT_LT(std::abs(rows.stage_energy_error_rel()), 1e-5);
}

TEST_F(Protocols, UndrainedTestKeepsTheVolume) {
    const auto rows =
        run("undrained", materials + cell + consolidate(0.1) + axial("undrained_triaxial", 0.05));
    for (double dv : rows.change("eps_v")) EXPECT_LT(std::abs(dv), 1e-6);
    const json& results = summary.at("stages").at(1).at("results");
    EXPECT_LT(std::abs(results.at("volume_change_rel").get<double>()), 1e-6);
    EXPECT_TRUE(results.contains("excess_pore_pressure_Pa"));
    EXPECT_LT(std::abs(rows.stage_energy_error_rel()), 1e-5);
}

TEST_F(Protocols, CubeOfServoWallsRunsADrainedTest) {
    const std::string walls = grainlab::testing::servo_wall_cube("14 mm");
    const std::string gas = "\n[sample.gas]\ncount = 500\ngrading = { d50 = \"1.2 mm\", cu = 1.5 }\n";
    // Slower than in the cell: the walls' stress departs from the Love-Weber stress by the
    // particles' inertia, about 1.2% at 2 /s on this sample.
    const std::string stages =
        grainlab::testing::consolidation_stage(0.1, 200000, grainlab::testing::Loader::servo_walls) +
        axial("drained_triaxial", 0.03, "1 /s");
    const auto rows = run("cube", materials + walls + gas + stages);
    // The walls' stress is noisy row to row on 500 spheres: judged on the mean of the test.
    double sx = 0.0, sy = 0.0;
    for (std::size_t k = 1; k < rows.rows(); ++k) {
        sx += rows.at(k, "sxx");
        sy += rows.at(k, "syy");
        EXPECT_NEAR(rows.at(k, "sxx") / 1e5, 1.0, 0.05);
    }
    EXPECT_NEAR(sx / (rows.rows() - 1) / 1e5, 1.0, 0.01);
    EXPECT_NEAR(sy / (rows.rows() - 1) / 1e5, 1.0, 0.01);
    EXPECT_GT(rows.back("szz"), 1.2e5);
    EXPECT_LT(std::abs(rows.stage_energy_error_rel()), 1e-5);
}

}  // namespace
