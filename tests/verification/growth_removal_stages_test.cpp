// Issue 4, the growth and removal routes from a scenario: spheres placed at half size in a
// periodic cell grow to full size in a [stages.grow] stage (solid volume x 8 exactly, the
// radii at their targets), and a [stages.remove] stage takes away the requested fraction
// (round(0.1 N) particles), with the balance closed through both (W_growth, E_removed).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

using json = nlohmann::json;

class GrowthAndRemovalStages : public grainlab::testing::ScratchDirTest {};

TEST_F(GrowthAndRemovalStages, GrowToFullSizeThenRemoveATenth) {
    write("s.toml", grainlab::testing::soft_sand_scenario_head() + R"(
[box]
min = [0, 0, 0]
max = ["12 mm", "12 mm", "12 mm"]

[sample.gas]
count = 400
grading = { d50 = "1.2 mm", cu = 1.5 }
radius_factor = 0.5

[[stages]]
name = "grow"
steps = 60000
output_interval = 1000
[stages.grow]
factor = 2.0
rate = "100 /s"

[[stages]]
name = "remove"
steps = 2000
output_interval = 1000
[stages.remove]
fraction = 0.1
)");
    const std::string command = "cd \"" + dir_.string() + "\" && \"" GRAINLAB_BINARY
                                "\" run --no-report s.toml -o out 2>log.txt";
    const int raw = std::system(command.c_str());
    ASSERT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 0) << slurp(dir_ / "log.txt");
    const json s = json::parse(slurp(dir_ / "out/summary.json"));
    const json& grow = s.at("stages").at(0);
    EXPECT_EQ(grow.at("results").at("growth_complete"), true);
    const double placed = s.at("sample").at("solid_volume").get<double>();
    const double box = std::pow(12e-3, 3);
    // e = V / Vs - 1 with the full-size solid volume, 8 x the placed one.
    EXPECT_NEAR(grow.at("void_ratio").get<double>(), box / (8.0 * placed) - 1.0, 1e-9);
    EXPECT_GT(grow.at("ledger").at("W_growth").get<double>(), 0.0);
    const json& removal = s.at("stages").at(1);
    EXPECT_EQ(removal.at("results").at("removed_particles"), 40);
    EXPECT_GT(removal.at("ledger").at("E_removed").get<double>(), 0.0);
    for (const json* stage : {&grow, &removal})
        EXPECT_LT(std::abs(stage->at("energy_error_rel").get<double>()), 1e-3);
}

}  // namespace
