// Issue 20, paper 000's initial void ratio as a scenario value: [sample.gas] void_ratio = e
// with a grading gives N = round(V / ((1 + e) <v>)) spheres. For equal spheres of 1.2 mm in a
// 12 mm cube at e = 0.6 that is 1.728e-6 / (1.6 x 9.0478e-10) = 1193.6 -> 1194, whose void
// ratio at full size is 0.59955 (the summary says both), inserted at half size. A void ratio
// below random close packing of equal spheres (e = 1/0.634 - 1 = 0.577, paper 000's row 1
// asks 0.4) is refused before anything runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

using grainlab::testing::run_grainlab;

const std::string scenario = grainlab::testing::soft_sand_scenario_head() + R"(
[box]
min = [0, 0, 0]
max = ["12 mm", "12 mm", "12 mm"]
periodic = [false, false, false]

[sample.gas]
void_ratio = 0.6
grading = { d50 = "1.2 mm", cu = 1.0 }
radius_factor = 0.5

[[stages]]
name = "settle"
steps = 10
)";

class GasVoidRatio : public grainlab::testing::ScratchDirTest {};

TEST_F(GasVoidRatio, TheCountFollowsFromTheVoidRatio) {
    write("s.toml", scenario);
    ASSERT_EQ(run_grainlab(dir_, "run --no-report s.toml -o out", "log"), 0) << slurp(dir_ / "log");
    const auto summary = nlohmann::json::parse(slurp(dir_ / "out/summary.json"));
    EXPECT_EQ(summary.at("particle_count"), 1194);
    const auto& sample = summary.at("sample");
    EXPECT_EQ(sample.at("void_ratio_requested"), 0.6);
    EXPECT_NEAR(sample.at("void_ratio_of_count").get<double>(), 1.728e-6 / (1194 * 9.0477868e-10) - 1.0,
                1e-6);
    EXPECT_NEAR(sample.at("grading").at("d50").get<double>(), 0.6e-3, 1e-9)  // at half size
        << sample.dump();
}

TEST_F(GasVoidRatio, AVoidRatioBelowRandomClosePackingIsRefused) {
    write("s.toml", scenario);
    EXPECT_EQ(run_grainlab(dir_, "check s.toml --set sample.gas.void_ratio=0.4", "log"), 2);
    EXPECT_NE(slurp(dir_ / "log").find("sample.gas.void_ratio: expected a void ratio a random "
                                       "packing of this grading can reach, at least 0.577"),
              std::string::npos)
        << slurp(dir_ / "log");
    EXPECT_NE(slurp(dir_ / "log").find("found 0.4"), std::string::npos);
    // A wider grading packs denser: Cu = 6 reaches e = 0.4.
    EXPECT_EQ(run_grainlab(dir_,
                           "check s.toml --set sample.gas.void_ratio=0.4 --set "
                           "'sample.gas.grading={ d50 = \"1.2 mm\", cu = 6.0 }'",
                           "log"),
              0)
        << slurp(dir_ / "log");
    EXPECT_EQ(run_grainlab(dir_, "check s.toml --set sample.gas.count=10", "log"), 2);
    EXPECT_NE(slurp(dir_ / "log").find("sample.gas.void_ratio: expected either count or void_ratio, "
                                       "found both"),
              std::string::npos)
        << slurp(dir_ / "log");
}

}  // namespace
