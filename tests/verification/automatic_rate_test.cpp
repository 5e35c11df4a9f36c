// axial_strain_rate = "auto" (lab/axial_test_control.hpp): the loading rate of an axial test
// is the one whose inertia number I = rate d50 sqrt(rho / p') is the target, following p'.
// On 300 spheres in the periodic cell consolidated to 100 kPa, a drained compression at
// I = 1e-3 to 2 % axial strain:
//  - past the ramp (the first 1e-4 of axial strain) and the first steep rise of p' (to
//    5e-4), the inertia number of every row (the series' column, from the strain between
//    rows and the row's p') is the target within 3 %: the rate is set from the p' of the row
//    before, and p' rises by up to 3 % within one row early in the test;
//  - the rate rises with p' as sqrt(p'): the final rate over the first full one is the
//    square root of the mean-stress ratio within 2 %;
//  - the same test with servo walls (a cube of six plane walls) runs at the same I;
//  - a given axial_strain_rate with inertia_number is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/scenario_run.hpp"
#include "support/scenario_text.hpp"
#include "support/series_csv.hpp"

namespace {

using grainlab::testing::SeriesCsv;

std::string automatic_drained(double inertia) {
    return grainlab::testing::drained_shear_stage(
        "axial_strain_rate = \"auto\"\ninertia_number = " + std::to_string(inertia) + "\n",
        "axial_strain = 0.02\n");
}

class AutomaticRate : public grainlab::testing::ScenarioRunTest {
  protected:
    // Checks the rows past the ramp; returns the rate ratio check's inputs.
    void expect_target_inertia(const std::string& name, double target) {
        const SeriesCsv rows(dir_ / name / "shear.csv");
        ASSERT_GT(rows.rows(), 20u);
        std::size_t checked = 0;
        double first_rate = 0.0, first_p = 0.0, last_rate = 0.0, last_p = 0.0;
        for (std::size_t k = 1; k < rows.rows(); ++k) {
            if (rows.at(k - 1, "axial_strain") < 5e-4) continue;  // past the ramp and the first rise of p'
            const double inertia = rows.at(k, "inertia_number");
            EXPECT_NEAR(inertia, target, 0.03 * target) << name << " row " << k;
            const double rate = (rows.at(k, "axial_strain") - rows.at(k - 1, "axial_strain")) /
                                (rows.at(k, "time") - rows.at(k - 1, "time"));
            if (!checked) {
                first_rate = rate;
                first_p = rows.at(k - 1, "p");
            }
            last_rate = rate;
            last_p = rows.at(k - 1, "p");
            ++checked;
        }
        EXPECT_GT(checked, 10u);
        ASSERT_GT(last_p, 1.1 * first_p);  // the drained compression loaded the sample
        EXPECT_NEAR(last_rate / first_rate, std::sqrt(last_p / first_p),
                    0.02 * std::sqrt(last_p / first_p));
    }
};

TEST_F(AutomaticRate, PeriodicCellShearsAtTheTargetInertiaNumber) {
    const auto summary = run_scenario(
        "cell", grainlab::testing::soft_sand_scenario_head() +
                    grainlab::testing::periodic_sand_gas("12 mm", 300) +
                    grainlab::testing::consolidation_stage(0.1) + automatic_drained(1e-3));
    const auto& results = summary["stages"][1]["results"];
    EXPECT_EQ(results["stopped_by"], "axial_strain");
    EXPECT_EQ(results["inertia_number_target"], 1e-3);
    expect_target_inertia("cell", 1e-3);
}

TEST_F(AutomaticRate, ServoWallCubeShearsAtTheTargetInertiaNumber) {
    const std::string gas = "\n[sample.gas]\ncount = 300\ngrading = { d50 = \"1.2 mm\", cu = 1.5 }\n";
    const auto summary = run_scenario(
        "walls", grainlab::testing::soft_sand_scenario_head() +
                     grainlab::testing::servo_wall_cube("12 mm") + gas +
                     grainlab::testing::consolidation_stage(0.1, 200000,
                                                            grainlab::testing::Loader::servo_walls) +
                     automatic_drained(5e-4));
    EXPECT_EQ(summary["stages"][1]["results"]["stopped_by"], "axial_strain");
    expect_target_inertia("walls", 5e-4);
}

TEST_F(AutomaticRate, AGivenRateTakesNoInertiaNumber) {
    std::string text = grainlab::testing::soft_sand_scenario_head() +
                       grainlab::testing::periodic_sand_gas("12 mm", 50) +
                       automatic_drained(1e-3);
    text.replace(text.find("\"auto\""), 6, "\"2 /s\"");
    write("given.toml", text);
    EXPECT_EQ(grainlab::testing::run_grainlab(dir_, "check given.toml", "given.log"), 2);
    EXPECT_NE(slurp(dir_ / "given.log").find("stages[0].loading.inertia_number: expected no such key"),
              std::string::npos)
        << slurp(dir_ / "given.log");
}

}  // namespace
