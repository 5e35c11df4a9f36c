// Issue 4, the growth and removal routes from a scenario: spheres placed at half size in a
// periodic cell grow to full size in a [stages.grow] stage (solid volume x 8 exactly, the
// radii at their targets), and a [stages.remove] stage takes away the requested fraction
// (round(0.1 N) particles), with the balance closed through both (W_growth, E_removed); a
// count removes that many, and a count the sample does not have, or a count with a fraction,
// is refused (exit 2, naming the key).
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
    const std::string command = "cd \"" + dir_.string() +
                                "\" && \"" GRAINLAB_BINARY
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

std::string removal_scenario(const std::string& removal) {
    return grainlab::testing::soft_sand_scenario_head() + R"(
[box]
min = [0, 0, 0]
max = ["6 mm", "6 mm", "6 mm"]

[sample.gas]
count = 30
radius = "0.4 mm"

[[stages]]
name = "remove"
steps = 20
output_interval = 10
[stages.remove]
)" + removal +
           "\n";
}

TEST_F(GrowthAndRemovalStages, ACountRemovesThatManyAndNoMore) {
    write("count.toml", removal_scenario("count = 7"));
    write("too_many.toml", removal_scenario("count = 31"));
    write("both.toml", removal_scenario("count = 7\nfraction = 0.1"));
    const auto run = [&](const std::string& file) {
        return grainlab::testing::run_grainlab(dir_, "run --no-report " + file + " -o out-" + file,
                                               "log.txt");
    };
    ASSERT_EQ(run("count.toml"), 0) << slurp(dir_ / "log.txt");
    const json s = json::parse(slurp(dir_ / "out-count.toml/summary.json"));
    EXPECT_EQ(s.at("stages").at(0).at("results").at("removed_particles"), 7);
    EXPECT_EQ(run("too_many.toml"), 2);
    EXPECT_NE(slurp(dir_ / "log.txt").find("remove.count: expected at most the 30 particles"),
              std::string::npos)
        << slurp(dir_ / "log.txt");
    EXPECT_EQ(run("both.toml"), 2);
    EXPECT_NE(slurp(dir_ / "log.txt").find("exactly one of fraction, count and outside"),
              std::string::npos)
        << slurp(dir_ / "log.txt");
}

}  // namespace
