// Issue 20, `grainlab calibrate`: the speed of a single sphere fitted to a kinetic energy
// target, E = m v^2 / 2 at v = 1.5 m/s (m = 2670 kg/m3 x 4/3 pi (0.5 mm)^3), from a range of
// 0.5 to 3 m/s. Four latin-hypercube points, then BOBYQA: the objective falls below the
// initial design's best by many orders, the speed is found to 1e-6, best.toml is a runnable
// scenario with it, the report draws the search and the targets, --resume reruns nothing,
// and a bad calibration file names its key; a curve target's figure draws the fitted runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

using grainlab::testing::run_grainlab;

const std::string base = grainlab::testing::small_flying_gas(1, "1 m/s", 10);

// The shortest text that reads back to `value`.
std::string shortest(double value) {
    char text[32];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, value);
        if (std::strtod(text, nullptr) == value) break;
    }
    return text;
}

std::string calibration(double target) {
    return R"(
[calibration]
scenario = "base.toml"
initial_design = 4
max_evaluations = 20
tolerance = 1e-9

[[parameters]]
name = "speed"
key = "sample.gas.speed"
range = ["0.5 m/s", "3 m/s"]

[[targets]]
result = "fly.ledger.E_kin_t"
value = )" + shortest(target) + "\n";
}

class Calibrate : public grainlab::testing::ScratchDirTest {};

TEST_F(Calibrate, FindsTheSpeedOfAKineticEnergy) {
    const double mass = 2670.0 * 4.0 / 3.0 * M_PI * std::pow(0.5e-3, 3);
    write("base.toml", base);
    write("c.toml", calibration(0.5 * mass * 1.5 * 1.5));
    ASSERT_EQ(run_grainlab(dir_, "calibrate c.toml -o out", "log"), 0) << slurp(dir_ / "log");
    const auto result = nlohmann::json::parse(slurp(dir_ / "out/calibration.json"));
    EXPECT_NEAR(result.at("best_parameters").at("speed").get<double>(), 1.5, 1e-6) << result.dump(2);
    EXPECT_LT(result.at("best_objective").get<double>(),
              1e-6 * result.at("initial_best_objective").get<double>());
    const std::string history = slurp(dir_ / "out/history.csv");
    EXPECT_EQ(history.substr(0, history.find('\n')), "evaluation,phase,speed,status,objective,fly.ledger.E_kin_t");
    EXPECT_NE(history.find("\n001,initial,"), std::string::npos);
    EXPECT_NE(history.find(",bobyqa,"), std::string::npos);
    ASSERT_EQ(run_grainlab(dir_, "check out/best.toml >best.txt", "best.log"), 0) << slurp(dir_ / "best.log");
    EXPECT_NE(slurp(dir_ / "out/best.toml").find("speed = '1.4999"), std::string::npos)
        << slurp(dir_ / "out/best.toml");
    // The report: the best parameters and targets reached, the search, the target per
    // evaluation.
    const auto manifest = nlohmann::json::parse(slurp(dir_ / "out/report/manifest.json"));
    ASSERT_EQ(manifest.at("figures").size(), 3u) << manifest.dump(2);
    EXPECT_EQ(manifest.at("figures").at(0).at("file"), "objective.png");
    EXPECT_EQ(manifest.at("figures").at(2).at("file"), "target-1.png");
    EXPECT_NE(slurp(dir_ / "out/report.html").find("<td>fly.ledger.E_kin_t</td>"), std::string::npos);
    // Resumed, the deterministic search retraces its evaluations from their folders.
    write("out/evaluations/001/run.log", "kept\n");
    ASSERT_EQ(run_grainlab(dir_, "calibrate c.toml -o out --resume", "resume.log"), 0);
    EXPECT_EQ(slurp(dir_ / "out/evaluations/001/run.log"), "kept\n");
    EXPECT_EQ(slurp(dir_ / "out/history.csv"), history);
}

// A curve target (the kinetic energy over the stage's rows, as a laboratory curve would give
// a stress-strain curve): its figure draws the laboratory points against the best
// evaluation's series and the initial design's best.
TEST_F(Calibrate, ACurveTargetIsDrawnAgainstTheFittedRuns) {
    write("base.toml", base);
    const double mass = 2670.0 * 4.0 / 3.0 * M_PI * std::pow(0.5e-3, 3);
    const double energy = 0.5 * mass * 1.5 * 1.5;
    write("lab.csv", "time,E_kin_t\n0," + shortest(energy) + "\n5e-6," + shortest(energy) + "\n");
    // The calibration above with its result target replaced by the curve.
    std::string curve = calibration(energy);
    curve = curve.substr(0, curve.find("[[targets]]")) + R"([[targets]]
curve = "lab.csv"
stage = "fly"
x = "time"
y = "E_kin_t"
range = [0, 1e-5]
)";
    curve.replace(curve.find("max_evaluations = 20"), 20, "max_evaluations = 8");
    write("c.toml", curve);
    ASSERT_EQ(run_grainlab(dir_, "calibrate c.toml -o out", "log"), 0) << slurp(dir_ / "log");
    const auto calibration = nlohmann::json::parse(slurp(dir_ / "out/calibration.json"));
    ASSERT_EQ(calibration.at("targets").at(0).at("points").size(), 2u);
    const auto manifest = nlohmann::json::parse(slurp(dir_ / "out/report/manifest.json"));
    const auto& target = manifest.at("figures").at(2);
    EXPECT_EQ(target.at("file"), "target-1.png");
    EXPECT_EQ(target.at("stage"), "fly");
    // The laboratory points and the best run, and the initial design's best when the search
    // improved on it (evaluations 001 to 004 are the initial design).
    const bool improved = calibration.at("best_evaluation").get<std::string>() > "004";
    EXPECT_EQ(target.at("curves"), improved ? 3 : 2) << manifest.dump(2);
}

TEST_F(Calibrate, ABadCalibrationFileNamesTheKey) {
    write("base.toml", base);
    std::string bad = calibration(1e-6);
    bad.replace(bad.find("range = [\"0.5 m/s\", \"3 m/s\"]"), 28, "range = [\"3 m/s\", \"0.5 m/s\"]");
    write("bad.toml", bad);
    EXPECT_EQ(run_grainlab(dir_, "calibrate bad.toml -o out", "log"), 2);
    EXPECT_NE(slurp(dir_ / "log").find("parameters[0].range: expected a low bound below the high "
                                       "one, in the same dimension"),
              std::string::npos)
        << slurp(dir_ / "log");
}

}  // namespace
