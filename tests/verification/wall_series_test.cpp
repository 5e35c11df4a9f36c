// Every wall in the stage CSV (wall_<name>_fx, _fy, _fz, _stress, _area, _position,
// _contacts) and in summary.json (per stage `walls` and `wall_contacts`, apart from the
// particle contacts):
//  - a sphere at rest on a floor under gravity: the floor pushes up with m g (1e-9), one wall
//    contact, no particle contact;
//  - a cube of six walls, three of them servoed to 100 kPa: at the consolidated state each
//    servo wall's stress is within the stage's tolerance of 100 kPa, its area the face of the
//    box the walls enclose, and the mean of the three wall stresses equals the Love-Weber p
//    within 2 % (the walls carry what the sample carries).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace {

using grainlab::testing::SeriesCsv;
using json = nlohmann::json;

class WallSeries : public grainlab::testing::ScenarioRunTest {};

TEST_F(WallSeries, SphereAtRestOnAFloorWeighsOnIt) {
    write("ball.csv", "x,y,z,r\n0,0,0.001,0.001\n");  // touching the floor
    const json summary = run_scenario("out", grainlab::testing::steel_ball_over_floor(0.7) + R"(
[[stages]]
name = "settle"
steps = 20000
output_interval = 5000
)");
    const double weight = 7800.0 * 4.0 / 3.0 * std::numbers::pi * 1e-9 * 9.81;
    const SeriesCsv rows(dir_ / "out/settle.csv");
    EXPECT_NEAR(rows.back("wall_floor_fz"), weight, 1e-9 * weight);
    EXPECT_EQ(rows.back("wall_floor_fx"), 0.0);
    EXPECT_EQ(rows.back("wall_floor_contacts"), 1.0);
    EXPECT_EQ(rows.back("wall_floor_position"), 0.0);
    const json& stage = summary.at("stages").at(0);
    EXPECT_EQ(stage.at("contacts"), 0);
    EXPECT_EQ(stage.at("wall_contacts"), 1);
    EXPECT_EQ(stage.at("walls").at(0).at("name"), "floor");
    EXPECT_NEAR(stage.at("walls").at(0).at("force").at(2).get<double>(), weight, 1e-9 * weight);
}

TEST_F(WallSeries, ServoWallsCarryTheirTargetStress) {
    run_scenario("out", grainlab::testing::soft_sand_scenario_head() +
                            grainlab::testing::servo_wall_cube("14 mm") + R"(
[sample.gas]
count = 500
grading = { d50 = "1.2 mm", cu = 1.5 }
)" + grainlab::testing::consolidation_stage(0.1, 200000,
                                            grainlab::testing::Loader::servo_walls));
    const SeriesCsv rows(dir_ / "out/consolidate.csv");
    const double lx = rows.back("wall_maxx_position") + rows.back("wall_minx_position");
    const double ly = rows.back("wall_maxy_position") + rows.back("wall_miny_position");
    const double lz = rows.back("wall_maxz_position") + rows.back("wall_minz_position");
    // Positions along the inward normals: the upper walls' are -x_max (normal -x).
    EXPECT_LT(lx, 0.0);
    const double faces[3] = {ly * lz, lx * lz, lx * ly};
    double mean_stress = 0.0;
    int axis = 0;
    for (const char* wall : {"maxx", "maxy", "maxz"}) {
        const std::string w = std::string("wall_") + wall;
        EXPECT_NEAR(rows.back(w + "_stress") / 1e5, 1.0, 0.01) << wall;
        EXPECT_NEAR(rows.back(w + "_area"), faces[axis], 1e-12 * faces[axis]) << wall;
        EXPECT_GT(rows.back(w + "_contacts"), 10.0) << wall;
        mean_stress += rows.back(w + "_stress") / 3.0;
        ++axis;
    }
    EXPECT_NEAR(mean_stress / rows.back("p"), 1.0, 0.02);
    // A fixed lower wall carries what its servoed partner does (the sample is at rest).
    EXPECT_NEAR(rows.back("wall_minz_stress") / rows.back("wall_maxz_stress"), 1.0, 0.01);
}

}  // namespace
