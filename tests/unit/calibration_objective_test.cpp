// The calibration objective (campaign/calibration_objective.hpp) on a run folder written by
// hand: a result 10 % off its target with weight 2 gives 2 x 0.01; a curve q = 2 eps against
// the run's q = 2 eps + 0.1 (in units of the laboratory's largest |q|, 2 at eps = 1) gives a
// mean squared error of 0.05^2 at the points inside the run, and a point beyond the strain
// the run reached counts as an error of 1. A run that did not complete scores the penalty.
#include "grainlab/campaign/calibration_objective.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/scratch_dir.hpp"

namespace grainlab::campaign {
namespace {

class CalibrationObjective : public testing::ScratchDirTest {
  protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        write("summary.json", R"({"status": "complete", "stages": [{"name": "shear",
            "results": {"E50_Pa": 9.9e6}}]})");
        std::string csv = "step,axial_strain,q\n";
        for (int k = 0; k <= 10; ++k)
            csv += fmt::format("{},{},{}\n", k, 0.1 * k, 0.2 * k + 0.1);
        write("shear.csv", csv);
    }

    static Target result_target() {
        Target t;
        t.result = t.name = std::string("shear.results.E50_Pa");
        t.value = 11e6;
        t.weight = 2.0;
        return t;
    }

    static Target curve_target(double last_x) {
        Target t;
        t.name = std::string("shear.q");
        t.stage = std::string("shear");
        t.x = std::string("axial_strain");
        t.y = std::string("q");
        for (double x : {0.25, 0.5, last_x}) {
            t.curve_x.push_back(x);
            t.curve_y.push_back(2.0 * x);
        }
        return t;
    }
};

TEST_F(CalibrationObjective, ResultsAndCurves) {
    const Evaluation r = evaluate_run(dir_, {result_target()});
    ASSERT_TRUE(r.complete);
    EXPECT_NEAR(r.objective, 2.0 * 0.01, 1e-12);
    EXPECT_DOUBLE_EQ(r.target_values[0], 9.9e6);
    const Evaluation c = evaluate_run(dir_, {curve_target(1.0)});
    EXPECT_NEAR(c.objective, 0.05 * 0.05, 1e-9);
    EXPECT_NEAR(c.target_values[0], 0.05, 1e-9);
    // eps = 1.5 is beyond the run's 1.0: one point of three is off by the whole scale 3.
    const Evaluation beyond = evaluate_run(dir_, {curve_target(1.5)});
    const double e = 0.1 / 3.0;
    EXPECT_NEAR(beyond.objective, (2.0 * e * e + 1.0) / 3.0, 1e-9);
}

TEST_F(CalibrationObjective, ARunThatDidNotCompleteScoresThePenalty) {
    write("summary.json", R"({"status": "failed", "stages": []})");
    const Evaluation r = evaluate_run(dir_, {result_target()});
    EXPECT_FALSE(r.complete);
    EXPECT_EQ(r.objective, failed_objective);
}

}  // namespace
}  // namespace grainlab::campaign
