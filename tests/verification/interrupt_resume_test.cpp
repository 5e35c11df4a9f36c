// Issue 5 test 6: Ctrl-C (SIGINT) stops a run at the end of a step with a consistent
// summary ("status": "interrupted", exit status 130) and no time series that looks
// complete; `grainlab run --resume OUTDIR` then gives the same files as an uninterrupted
// run, whether the signal came in the first stage (a consolidation, run again from its
// start) or in the drained test (which goes on from the step it stopped at). A resume that
// is refused (the scenario edited since) changes nothing on disk, and a second run into a
// folder a run is writing to is refused. Issue 22 #12: a run killed with SIGKILL at any
// moment resumes from its newest checkpoint to the files of an uninterrupted run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

const std::string scenario = grainlab::testing::soft_sand_scenario_head() +
                             grainlab::testing::periodic_sand_gas("12 mm", 300) +
                             grainlab::testing::consolidation_stage(0.1, 100000) + R"(

[[stages]]
name = "shear"
protocol = "drained_triaxial"
steps = 400000
output_interval = 500
[stages.loading]
confining = "100 kPa"
axial_strain_rate = "4 /s"
[stages.stop]
axial_strain = 0.04
[stages.damping]
local = 0.05  # the stage's own, not the scenario's 0.3: the saved state carries it
)";

class InterruptResume : public grainlab::testing::ScratchDirTest {
  protected:
    int shell(const std::string& command) {
        const int raw = std::system(("cd \"" + dir_.string() + "\" && " + command).c_str());
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }

    // Runs into `out`, sends SIGINT once the log shows `marker` (and a moment more), and
    // returns the run's exit status.
    int run_and_interrupt(const std::string& out, const std::string& marker) {
        return shell("(\"" GRAINLAB_BINARY "\" run --no-report s.toml -o " + out + " 2>" + out +
                     ".log & pid=$!; while kill -0 $pid 2>/dev/null && ! grep -qF \"" + marker + "\" " + out +
                     ".log 2>/dev/null; do sleep 0.02; done; sleep 0.2; kill -INT $pid; wait "
                     "$pid; exit $?)");
    }

    // The names of the regular files under `out` (the logs are beside it).
    std::set<std::string> files_of(const std::string& out) {
        std::set<std::string> names;
        for (const auto& entry : fs::recursive_directory_iterator(dir_ / out))
            if (entry.is_regular_file()) names.insert(fs::relative(entry.path(), dir_ / out));
        return names;
    }

    void expect_same_as_uninterrupted(const std::string& out) {
        for (const char* file : {"consolidate.csv", "shear.csv", "sample-shear.csv",
                                 "sample-shear.state", "shear_work.csv", "roses/shear_end.csv",
                                 "roses/shear_peak.csv"})
            EXPECT_TRUE(slurp(dir_ / "whole" / file) == slurp(dir_ / out / file)) << file;
        auto whole = nlohmann::json::parse(slurp(dir_ / "whole/summary.json"));
        auto resumed = nlohmann::json::parse(slurp(dir_ / out / "summary.json"));
        EXPECT_EQ(whole, resumed);
    }
};

TEST_F(InterruptResume, ResumedRunEqualsAnUninterruptedOne) {
    write("s.toml", scenario);
    ASSERT_EQ(shell("\"" GRAINLAB_BINARY "\" run --no-report s.toml -o whole 2>whole.log"), 0);

    for (const auto& [out, marker] : {std::pair<std::string, std::string>{"early", "[mu_prep"},
                                      {"late", "stage 'shear'"}}) {
        ASSERT_EQ(run_and_interrupt(out, marker), 130) << slurp(dir_ / (out + ".log"));
        const auto summary = nlohmann::json::parse(slurp(dir_ / out / "summary.json"));
        EXPECT_EQ(summary.at("status"), "interrupted");
        EXPECT_EQ(summary.at("exit_status"), 130);
        const bool mid_test = out == "late";
        EXPECT_EQ(summary.contains("resume_stage_steps"), mid_test);
        EXPECT_EQ(fs::exists(dir_ / out / "checkpoint-a.progress"), mid_test);
        EXPECT_FALSE(fs::exists(dir_ / out / "shear.csv"));  // only shear.csv.partial
        EXPECT_NE(slurp(dir_ / (out + ".log")).find("grainlab run --resume " + out),
                  std::string::npos);
        ASSERT_EQ(shell("\"" GRAINLAB_BINARY "\" run --no-report --resume " + out + " 2>" + out +
                        "-resume.log"),
                  0)
            << slurp(dir_ / (out + "-resume.log"));
        if (mid_test) {
            const long long steps = summary.at("resume_stage_steps");
            EXPECT_GT(steps, 0);
            EXPECT_NE(slurp(dir_ / (out + "-resume.log"))
                          .find("resumed at stage 'shear' after " + std::to_string(steps) +
                                " of its steps"),
                      std::string::npos)
                << slurp(dir_ / (out + "-resume.log"));
        }
        expect_same_as_uninterrupted(out);
    }
    // A finished run cannot be resumed.
    EXPECT_EQ(shell("\"" GRAINLAB_BINARY "\" run --resume whole 2>again.log"), 2);
    EXPECT_NE(slurp(dir_ / "again.log").find("expected \"interrupted\""), std::string::npos);
}

// A refused --resume changes nothing on disk: with the scenario edited after the
// interruption the resume is exit 2 and every file of the interrupted run is as it was, so
// that once the scenario is restored the resume goes on and gives the uninterrupted files.
TEST_F(InterruptResume, ARefusedResumeLeavesTheRunResumable) {
    write("s.toml", scenario);
    ASSERT_EQ(shell("\"" GRAINLAB_BINARY "\" run --no-report s.toml -o whole 2>whole.log"), 0);
    ASSERT_EQ(run_and_interrupt("cut", "stage 'shear'"), 130) << slurp(dir_ / "cut.log");
    std::map<std::string, std::string> before;
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / "cut"))
        if (entry.is_regular_file()) before[entry.path().string()] = slurp(entry.path());
    std::string edited = scenario;
    edited.replace(edited.find("axial_strain = 0.04"), 19, "axial_strain = 0.05");
    write("s.toml", edited);
    EXPECT_EQ(shell("\"" GRAINLAB_BINARY "\" run --no-report --resume cut 2>refused.log"), 2);
    EXPECT_NE(slurp(dir_ / "refused.log").find("the scenario has changed"), std::string::npos)
        << slurp(dir_ / "refused.log");
    std::map<std::string, std::string> after;
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / "cut"))
        if (entry.is_regular_file()) after[entry.path().string()] = slurp(entry.path());
    EXPECT_TRUE(before == after) << "the refused resume changed the run's files";
    write("s.toml", scenario);
    ASSERT_EQ(shell("\"" GRAINLAB_BINARY "\" run --no-report --resume cut 2>resumed.log"), 0)
        << slurp(dir_ / "resumed.log");
    expect_same_as_uninterrupted("cut");
}

// Two runs into one folder: the second is refused with exit 2 naming the first one's pid,
// and writes nothing there (the first run's summary is its own, "interrupted" once it is
// stopped, not the second one's failure).
TEST_F(InterruptResume, ASecondRunIntoTheSameFolderIsRefused) {
    write("s.toml", scenario);
    const int status = shell(
        "(\"" GRAINLAB_BINARY "\" run --no-report s.toml -o busy 2>busy.log & pid=$!; "
        "while ! grep -qF \"[mu_prep\" busy.log 2>/dev/null; do sleep 0.02; done; "
        "\"" GRAINLAB_BINARY "\" run --no-report s.toml -o busy 2>second.log; second=$?; "
        "echo $pid > first.pid; kill -INT $pid; wait $pid; exit $second)");
    EXPECT_EQ(status, 2) << slurp(dir_ / "second.log");
    std::string pid = slurp(dir_ / "first.pid");
    pid.erase(pid.find_last_not_of("\n") + 1);
    EXPECT_NE(slurp(dir_ / "second.log").find("busy: another grainlab run (pid " + pid +
                                              ") is writing here"),
              std::string::npos)
        << slurp(dir_ / "second.log");
    EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "busy/summary.json")).at("status"), "interrupted");
}

// Issue 22 #12, the fault-injection test: SIGKILL at ten moments spread over a two-stage run
// (the consolidation, which restarts from its start, and the drained test, which goes on
// from its newest checkpoint, saved every 400 steps), then --resume: every time the same
// files, byte for byte, as the uninterrupted run, and no file more or less.
TEST_F(InterruptResume, AKilledRunResumesToTheFilesOfAnUninterruptedOne) {
    write("s.toml", scenario + "\n[output]\ncheckpoint_interval = 400\n");
    const auto started = std::chrono::steady_clock::now();
    ASSERT_EQ(shell("\"" GRAINLAB_BINARY "\" run --no-report s.toml -o whole 2>whole.log"), 0);
    const double whole_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::mt19937 random(22);
    std::uniform_real_distribution<double> moment(0.05, 0.9);
    int mid_test = 0;
    for (int trial = 0; trial < 10; ++trial) {
        const std::string out = "killed" + std::to_string(trial);
        const double delay = moment(random) * whole_seconds;
        // The kill comes once the first stage is under way (a summary to resume exists).
        const int status = shell(
            "(\"" GRAINLAB_BINARY "\" run --no-report s.toml -o " + out + " 2>" + out +
            ".log & pid=$!; while kill -0 $pid 2>/dev/null && ! grep -qF \"stage 'consolidate'\" " +
            out + ".log 2>/dev/null; do sleep 0.01; done; sleep " + std::to_string(delay) +
            "; kill -KILL $pid; wait $pid; exit $?)");
        std::cout << out << ": killed " << delay << " s into the first stage: ";
        if (status == 0) {
            std::cout << "it had finished\n";
            continue;  // nothing to resume
        }
        ASSERT_EQ(status, 128 + 9) << slurp(dir_ / (out + ".log"));
        ASSERT_EQ(nlohmann::json::parse(slurp(dir_ / out / "summary.json")).at("status"),
                  "running");
        ASSERT_EQ(shell("\"" GRAINLAB_BINARY "\" run --no-report --resume " + out + " 2>" + out +
                        "-resume.log"),
                  0)
            << slurp(dir_ / (out + "-resume.log"));
        const std::string log = slurp(dir_ / (out + "-resume.log"));
        EXPECT_NE(log.find("ended without a word"), std::string::npos) << log;
        const bool from_checkpoint = log.find("of its steps") != std::string::npos;
        std::cout << (from_checkpoint ? "resumed mid-test\n" : "resumed from a stage start\n");
        mid_test += from_checkpoint;
        expect_same_as_uninterrupted(out);
        EXPECT_EQ(files_of(out), files_of("whole")) << out;
    }
    EXPECT_GE(mid_test, 3) << "too few kills went on mid-test from a checkpoint";
}

}  // namespace
