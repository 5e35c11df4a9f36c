// Issue 22 #3: a face of [box] across a non-periodic axis is not a wall. A sphere started
// at 10 m/s towards it leaves the box (it travels some 20 mm in the 2,000 steps of about
// 1 us, the face is 1 mm away), and the run says so once for the stage; a sphere at rest inside gives no warning.
// (A CSV sphere outside a closed box is refused: invalid_inputs/csv_outside_closed_box.)
#include <gtest/gtest.h>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

using grainlab::testing::run_grainlab;

const std::string& closed_box_scenario() {
    static const std::string text =
        grainlab::testing::soft_sand_scenario_head() + R"(
[box]
min = [0, 0, 0]
max = ["10 mm", "10 mm", "10 mm"]
periodic = [false, false, false]

[sample]
csv = "p.csv"

[[stages]]
name = "fly"
steps = 2000
)";
    return text;
}

class ClosedBoxFaces : public grainlab::testing::ScratchDirTest {};

TEST_F(ClosedBoxFaces, AParticleThatLeavesTheBoxIsReported) {
    write("s.toml", closed_box_scenario());
    write("p.csv", "x,y,z,r,vx\n0.009,0.005,0.005,0.0005,10\n0.003,0.005,0.005,0.0005,0\n");
    ASSERT_EQ(run_grainlab(dir_, "run --no-report s.toml -o out", "log"), 0) << slurp(dir_ / "log");
    EXPECT_NE(slurp(dir_ / "log").find("warning: stage 'fly': 1 particle left [box] through its "
                                       "non-periodic faces, which are not walls"),
              std::string::npos)
        << slurp(dir_ / "log");
    write("p.csv", "x,y,z,r,vx\n0.003,0.005,0.005,0.0005,0\n");
    ASSERT_EQ(run_grainlab(dir_, "run --no-report s.toml -o still", "log"), 0);
    EXPECT_EQ(slurp(dir_ / "log").find("left [box]"), std::string::npos) << slurp(dir_ / "log");
}

}  // namespace
