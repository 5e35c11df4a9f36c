// Issue 4 test 5, "save and reload reproduces the run exactly": a scenario run in one go
// (consolidate, then shear) and the same run split in two (consolidate; then a scenario that
// starts from sample-consolidate.state and shears) write byte-identical shear time series,
// final particles and final states, for the periodic cell and for a cube of servo walls.
// A state that does not fit the scenario, or is cut short, is refused with status 2; its
// materials are matched to the scenario's by name.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"
#include "support/series_csv.hpp"

namespace {

namespace fs = std::filesystem;

const std::string head = grainlab::testing::soft_sand_scenario_head();

const std::string gas = R"(
[sample.gas]
count = 300
grading = { d50 = "1.2 mm", cu = 1.5 }
)";

const std::string from_state = R"(
[sample]
state = "first/sample-consolidate.state"
)";

const std::string consolidate = R"(
[[stages]]
name = "consolidate"
steps = 100000
output_interval = 500
[stages.cell]
max_strain_rate = "40 /s"
[stages.consolidate]
pressure = "100 kPa"
friction = 0.1
)";

const std::string cell = R"(
[box]
min = [0, 0, 0]
max = ["12 mm", "12 mm", "12 mm"]
)";

const std::string cell_shear = R"(
[[stages]]
name = "shear"
steps = 4000
output_interval = 500
[stages.cell]
x = { stress = "100 kPa" }
y = { stress = "100 kPa" }
z = { strain_rate = "1 /s" }
)";

std::string cube_walls() { return grainlab::testing::servo_wall_cube(); }

const std::string wall_shear = R"(
[[stages]]
name = "shear"
steps = 4000
output_interval = 500
wall_servo = { maxz = { stress = "100 kPa", active = false } }
wall_velocity = { maxz = [0, 0, "-0.01 m/s"] }
)";

class SampleState : public grainlab::testing::ScratchDirTest {
  protected:
    int run(const std::string& name, const std::string& scenario) {
        write(name + ".toml", scenario);
        return grainlab::testing::run_grainlab(
            dir_, "run --no-report " + name + ".toml -o " + name, name + ".log");
    }
    std::string log(const std::string& name) { return slurp(dir_ / (name + ".log")); }

    void expect_split_run_identical(const std::string& boundaries, const std::string& shear) {
        ASSERT_EQ(run("whole", head + boundaries + gas + consolidate + shear), 0) << log("whole");
        ASSERT_EQ(run("first", head + boundaries + gas + consolidate), 0) << log("first");
        ASSERT_EQ(run("second", head + boundaries + from_state + shear), 0) << log("second");
        for (const char* file : {"shear.csv", "sample-shear.csv", "sample-shear.state"}) {
            const std::string whole = slurp(dir_ / "whole" / file);
            ASSERT_FALSE(whole.empty()) << file;
            EXPECT_TRUE(whole == slurp(dir_ / "second" / file)) << file << " differs";
        }
        EXPECT_TRUE(slurp(dir_ / "whole/sample-consolidate.state") ==
                    slurp(dir_ / "first/sample-consolidate.state"));
    }
};

TEST_F(SampleState, PeriodicCellRestartsBitForBit) { expect_split_run_identical(cell, cell_shear); }

// A state saved while the cell shears carries its tilt and shear rates: simple shear split
// in two stages, the second from the first one's state.
TEST_F(SampleState, ShearedCellRestartsBitForBit) {
    auto simple_shear = [](const char* name) {
        return std::string(R"(
[[stages]]
name = ")") + name + R"("
steps = 2000
output_interval = 500
[stages.cell]
x = { stress = "100 kPa" }
y = { stress = "100 kPa" }
z = { stress = "100 kPa" }
xy = { strain_rate = "20 /s" }
xz = { strain_rate = "5 /s" }
)";
    };
    const std::string first_state = R"(
[sample]
state = "first/sample-shear_a.state"
)";
    ASSERT_EQ(run("whole", head + cell + gas + consolidate + simple_shear("shear_a") +
                               simple_shear("shear_b")),
              0)
        << log("whole");
    ASSERT_EQ(run("first", head + cell + gas + consolidate + simple_shear("shear_a")), 0)
        << log("first");
    ASSERT_EQ(run("second", head + cell + first_state + simple_shear("shear_b")), 0)
        << log("second");
    for (const char* file : {"shear_b.csv", "sample-shear_b.csv", "sample-shear_b.state"}) {
        const std::string whole = slurp(dir_ / "whole" / file);
        ASSERT_FALSE(whole.empty()) << file;
        EXPECT_TRUE(whole == slurp(dir_ / "second" / file)) << file << " differs";
    }
}

TEST_F(SampleState, ServoWallCubeRestartsBitForBit) {
    expect_split_run_identical(cube_walls(), wall_shear);
}

// A state saved with local damping on, continued by a scenario without damping: the saved
// damping forces are not applied, so no damping is booked at all (not even in the first
// half kick), and the balance still closes.
TEST_F(SampleState, ContinuingWithoutDampingBooksNone) {
    ASSERT_EQ(run("first", head + cell + gas + consolidate), 0) << log("first");
    std::string undamped_head = head;
    const std::string damped = "local = 0.3";
    undamped_head.replace(undamped_head.find(damped), damped.size(), "local = 0");
    ASSERT_EQ(run("second", undamped_head + cell + from_state + cell_shear), 0) << log("second");
    const grainlab::testing::SeriesCsv shear(dir_ / "second/shear.csv");
    ASSERT_GE(shear.rows(), 2u);
    for (std::size_t r = 0; r < shear.rows(); ++r)
        EXPECT_EQ(shear.at(r, "E_damp_local"), shear.front("E_damp_local")) << "row " << r;
    EXPECT_LT(std::abs(shear.back("energy_error") - shear.front("energy_error")),
              1e-6 * std::abs(shear.back("W_boundary") - shear.front("W_boundary")));
}

TEST_F(SampleState, StateThatDoesNotFitTheScenarioIsRefused) {
    ASSERT_EQ(run("first", head + cell + gas + consolidate), 0) << log("first");
    // The cell's state into a scenario with walls.
    EXPECT_EQ(run("walls", head + cube_walls() + from_state + wall_shear), 2);
    EXPECT_NE(log("walls").find("sample-consolidate.state: not a state file this build can read"),
              std::string::npos)
        << log("walls");
    // A state cut short.
    const std::string state = slurp(dir_ / "first/sample-consolidate.state");
    write("first/sample-consolidate.state", state.substr(0, state.size() / 2));
    EXPECT_EQ(run("cut", head + cell + from_state + cell_shear), 2);
    EXPECT_NE(log("cut").find("sample-consolidate.state: damaged state: it does not end with its "
                              "checksum (truncated"),
              std::string::npos)
        << log("cut");
}

// A saved state damaged anywhere (a flipped byte, eight bytes overwritten, a truncation) is
// refused with exit 2 before any of it is read: no crash, no allocation from a damaged count,
// no state accepted as another (the CRC-32C of core/checked_record.hpp).
TEST_F(SampleState, ADamagedStateIsRefusedWhereverItIsDamaged) {
    ASSERT_EQ(run("first", head + cell + gas + consolidate), 0) << log("first");
    const std::string state = slurp(dir_ / "first/sample-consolidate.state");
    ASSERT_GT(state.size(), 1000u);
    write("check.toml", head + cell + from_state + cell_shear);
    auto expect_refused = [&](const std::string& bytes, const std::string& what) {
        write("first/sample-consolidate.state", bytes);
        EXPECT_EQ(grainlab::testing::run_grainlab(dir_, "check check.toml", "check.log"), 2) << what;
        EXPECT_NE(log("check").find("sample-consolidate.state: damaged state: "), std::string::npos)
            << what << ": " << log("check");
    };
    std::uint64_t seed = 12345;
    for (int k = 0; k < 40; ++k) {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        const std::size_t at = (seed >> 20) % state.size();
        std::string flipped = state;
        flipped[at] = static_cast<char>(flipped[at] ^ (1 << (k % 8)));
        expect_refused(flipped, "flip at " + std::to_string(at));
        std::string overwritten = state;
        const std::size_t from = std::min(at, state.size() - 8);
        for (std::size_t b = from; b < from + 8; ++b) overwritten[b] = static_cast<char>(0xFF);
        if (overwritten != state) expect_refused(overwritten, "overwrite at " + std::to_string(from));
    }
    for (std::size_t length : {std::size_t{0}, std::size_t{7}, state.size() / 3, state.size() - 1})
        expect_refused(state.substr(0, length), "cut to " + std::to_string(length));
}

// A state's materials are the scenario's by name, not by position: the scenario continuing
// it may list them in another order (the continuation is the same, byte for byte), and one
// that lacks a material of the state is refused naming it.
TEST_F(SampleState, MaterialsAreMatchedByName) {
    ASSERT_EQ(run("first", head + cell + gas + consolidate), 0) << log("first");
    ASSERT_EQ(run("second", head + cell + from_state + cell_shear), 0) << log("second");
    const std::size_t sand = head.find("[[materials]]"), wall = head.find("[[materials]]", sand + 1);
    const std::string reordered =
        head.substr(0, sand) + head.substr(wall) + "\n" + head.substr(sand, wall - sand);
    ASSERT_LT(reordered.find("name = \"wall\""), reordered.find("name = \"sand\""));
    ASSERT_EQ(run("reordered", reordered + cell + from_state + cell_shear), 0) << log("reordered");
    EXPECT_TRUE(slurp(dir_ / "second/shear.csv") == slurp(dir_ / "reordered/shear.csv"));
    std::string renamed = head;
    renamed.replace(renamed.find("name = \"sand\""), 13, "name = \"quartz\"");
    EXPECT_EQ(run("renamed", renamed + cell + from_state + cell_shear), 2);
    EXPECT_NE(log("renamed").find("its material 'sand' is not among the scenario's [quartz, wall]"),
              std::string::npos)
        << log("renamed");
}

}  // namespace
