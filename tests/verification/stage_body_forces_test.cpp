// Per-stage damping and gravity ([stages.damping], a stage's `gravity`): a stage runs with its
// own and the next one with the scenario's, the change takes effect at the stage's first step
// (the present forces are re-evaluated with the new body forces, so no damping or weight of
// the earlier stage acts or is booked after it), summary.json says what each stage ran with,
// and the ledger closes across the change.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace {

using grainlab::testing::SeriesCsv;

class StageBodyForces : public grainlab::testing::ScenarioRunTest {};

// Settle with local damping (the scenario's 0.3), then shear without: not a joule of
// damping is booked in the shear, and its balance closes.
TEST_F(StageBodyForces, SettleWithDampingThenShearWithout) {
    const std::string shear = R"(
[[stages]]
name = "shear"
steps = 3000
output_interval = 500
[stages.cell]
x = { stress = "100 kPa" }
y = { stress = "100 kPa" }
z = { strain_rate = "2 /s" }
[stages.damping]
local = 0
)";
    const auto s = run_scenario("out", grainlab::testing::soft_sand_scenario_head() +
                                           grainlab::testing::periodic_sand_gas("12 mm", 300) +
                                           grainlab::testing::consolidation_stage(0.1, 100000) +
                                           shear);
    const SeriesCsv consolidation(dir_ / "out/consolidate.csv");
    EXPECT_GT(consolidation.back("E_damp_local"), consolidation.front("E_damp_local"));
    const SeriesCsv rows(dir_ / "out/shear.csv");
    ASSERT_GE(rows.rows(), 6u);
    for (std::size_t r = 0; r < rows.rows(); ++r)
        EXPECT_EQ(rows.at(r, "E_damp_local"), rows.front("E_damp_local")) << "row " << r;
    EXPECT_GT(rows.back("E_friction"), rows.front("E_friction"));
    EXPECT_LT(std::abs(rows.stage_energy_error_rel()), 1e-5);
    EXPECT_EQ(s.at("stages").at(0).at("damping").at("local"), 0.3);
    EXPECT_EQ(s.at("stages").at(1).at("damping").at("local"), 0.0);
}

// A sphere in free flight under gravity, then a stage without: from the second stage's first
// step on its velocity does not change (the weight of the first stage does not act in the
// first half kick), gravity does no more work, and the balance is the first stage's.
TEST_F(StageBodyForces, GravitySwitchedOffBetweenStages) {
    write("ball.csv", "x,y,z,r,vx,vy,vz\n0,0,0.5,0.001,0.1,0,2\n");
    const std::string scenario = grainlab::testing::steel_ball_over_floor(0.0) + R"(
[[stages]]
name = "rise"
steps = 1000
output_interval = 250
[[stages]]
name = "drift"
steps = 1000
output_interval = 250
gravity = [0, 0, 0]
[[stages]]
name = "fall"
steps = 1000
output_interval = 250
)";
    const auto s = run_scenario("out", scenario);
    const SeriesCsv rise(dir_ / "out/rise.csv"), drift(dir_ / "out/drift.csv"),
        fall(dir_ / "out/fall.csv");
    EXPECT_GT(rise.back("W_gravity"), rise.front("W_gravity") - 1.0);  // a column, read
    EXPECT_LT(rise.back("W_gravity"), rise.front("W_gravity"));         // it rose: work < 0
    for (std::size_t r = 0; r < drift.rows(); ++r) {
        EXPECT_EQ(drift.at(r, "E_kin_t"), drift.front("E_kin_t")) << "row " << r;
        EXPECT_EQ(drift.at(r, "W_gravity"), drift.front("W_gravity")) << "row " << r;
    }
    EXPECT_EQ(drift.front("E_kin_t"), rise.back("E_kin_t"));
    // Gravity back (the scenario's) in the third stage: the ball slows again.
    EXPECT_LT(fall.back("E_kin_t"), fall.front("E_kin_t"));
    // Free flight: the only error is the round-off of the kicks (on the kinetic energy).
    const double scale = rise.front("E_kin_t");
    EXPECT_LT(std::abs(fall.back("energy_error")), 1e-12 * scale + 1e-18);
    EXPECT_EQ(s.at("stages").at(1).at("gravity"), nlohmann::json::array({0.0, 0.0, 0.0}));
    EXPECT_EQ(s.at("stages").at(2).at("gravity").at(2), -9.81);
}

}  // namespace
