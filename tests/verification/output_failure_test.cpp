// Issue 22 #11: an output that cannot be written. On a full file system (a tmpfs of 120 KB,
// mounted for the test) a run is warned up front that the disk is short, stops at the first
// failed write of its time series, long before the stage ends, with exit status 74 and the
// system's reason naming the file; its incomplete file is removed and the summary says
// "failed" with that status. An output folder that cannot be made gives exit 2 and why.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <nlohmann/json.hpp>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using grainlab::testing::run_grainlab;

const std::string scenario = grainlab::testing::soft_sand_scenario_head() +
                             grainlab::testing::periodic_sand_gas("12 mm", 300) + R"(
[[stages]]
name = "collide"
steps = 20000
output_interval = 5
)";

class OutputFailure : public grainlab::testing::ScratchDirTest {
  protected:
    void TearDown() override {
        if (mounted_) umount((dir_ / "disk").c_str());
        ScratchDirTest::TearDown();
    }
    bool mounted_ = false;
};

TEST_F(OutputFailure, AFullDiskStopsTheRunAtOnceWithExitStatus74) {
    write("s.toml", scenario);
    fs::create_directories(dir_ / "disk");
    if (mount("tmpfs", (dir_ / "disk").c_str(), "tmpfs", 0, "size=120k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): " << std::strerror(errno);
    mounted_ = true;
    EXPECT_EQ(run_grainlab(dir_, "run --no-report s.toml -o disk/out", "log"), 74);
    const std::string log = slurp(dir_ / "log");
    EXPECT_NE(log.find("grainlab: warning: disk/out: 0.0"), std::string::npos) << log;
    EXPECT_NE(log.find("MB free, and the run may write up to"), std::string::npos) << log;
    EXPECT_NE(log.find("output failed: writing disk/out/collide.csv.partial: No space left on "
                       "device"),
              std::string::npos)
        << log;
    // Found at the first full buffer of rows, not when the stage ends.
    EXPECT_EQ(log.find("step 2000/20000"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir_ / "disk/out/collide.csv.partial"));
    EXPECT_FALSE(fs::exists(dir_ / "disk/out/collide.csv"));
    const auto summary = nlohmann::json::parse(slurp(dir_ / "disk/out/summary.json"));
    EXPECT_EQ(summary.at("status"), "failed");
    EXPECT_EQ(summary.at("exit_status"), 74);
}

TEST_F(OutputFailure, AnOutputFolderThatCannotBeMadeIsAnInputError) {
    write("s.toml", scenario);
    EXPECT_EQ(run_grainlab(dir_, "run --no-report s.toml -o /proc/self/out", "log"), 2);
    EXPECT_NE(slurp(dir_ / "log").find("/proc/self/out: cannot create the output folder: "),
              std::string::npos)
        << slurp(dir_ / "log");
    write("file", "not a folder");
    EXPECT_EQ(run_grainlab(dir_, "run --no-report s.toml -o file", "log"), 2);
    EXPECT_NE(slurp(dir_ / "log").find("file: cannot create the output folder: "),
              std::string::npos)
        << slurp(dir_ / "log");
}

}  // namespace
