// Issue 4, tests 2-4: isotropic consolidation through the binary. The periodic cell and a
// cube of servo walls reach p0 within 1% with principal stresses within 2% of each other,
// the cell isotropic in the full tensor (q/p below 2%, shear stresses included: its shear is
// servoed to zero; without that servo this sample kept sxy = 3.4% of p, q/p = 6.2%);
// a lower preparation friction gives a denser sample; a target void ratio inside the
// reachable range is hit within its tolerance, and one outside it (denser than random close
// packing for equal spheres) stops with status 2 and the range found; servo caps given as
// "auto" are those of the inertia number at p0.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"
#include "support/series_csv.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string materials = grainlab::testing::soft_sand_scenario_head();

std::string periodic_sample(int count, double side_mm, const std::string& grading) {
    std::ostringstream s;
    s << "\n[box]\nmin = [0, 0, 0]\nmax = [\"" << side_mm << " mm\", \"" << side_mm << " mm\", \""
      << side_mm << " mm\"]\n\n[sample.gas]\ncount = " << count << "\ngrading = " << grading
      << "\n";
    return s.str();
}

std::string consolidation(const std::string& extra) {
    return R"(
[[stages]]
name = "consolidate"
steps = 100000
output_interval = 500
[stages.cell]
max_strain_rate = "40 /s"
[stages.consolidate]
pressure = "100 kPa"
)" + extra;
}

class Consolidation : public grainlab::testing::ScratchDirTest {
  protected:
    struct Outcome {
        int status = -1;
        std::string log;
        json summary;
    };

    Outcome run(const std::string& name, const std::string& scenario) {
        write(name + ".toml", scenario);
        Outcome o;
        o.status = grainlab::testing::run_grainlab(
            dir_, "run --no-report " + name + ".toml -o " + name, name + ".log");
        o.log = slurp(dir_ / (name + ".log"));
        if (fs::exists(dir_ / name / "summary.json"))
            o.summary = json::parse(slurp(dir_ / name / "summary.json"));
        return o;
    }

    static const json& stage(const Outcome& o) { return o.summary.at("stages").at(0); }

    // Mean and principal stresses at the end, from the stage's last time-series row.
    void expect_isotropic_at(const Outcome& o, const std::string& name, double p0) {
        ASSERT_EQ(o.status, 0) << o.log;
        const grainlab::testing::SeriesCsv csv(dir_ / name / "consolidate.csv");
        EXPECT_NEAR(csv.back("p") / p0, 1.0, 0.01);
        for (const char* axis : {"sxx", "syy", "szz"})
            EXPECT_NEAR(csv.back(axis) / csv.back("p"), 1.0, 0.02) << axis;
        const json& eq = stage(o).at("results").at("phases").back().at("equilibrium");
        EXPECT_LE(eq.at("stress_error").get<double>(), 0.01);
        EXPECT_LE(eq.at("anisotropy").get<double>(), 0.02);
        EXPECT_LE(eq.at("unbalanced_force_ratio").get<double>(), 0.01);
    }
};

const std::string narrow_grading = R"({ d50 = "1.2 mm", cu = 1.5 })";

TEST_F(Consolidation, PeriodicCellReachesP0Isotropically) {
    const auto o = run("cell", materials + periodic_sample(500, 14, narrow_grading) +
                                   consolidation("friction = 0.1\n"));
    expect_isotropic_at(o, "cell", 1e5);
    const grainlab::testing::SeriesCsv csv(dir_ / "cell" / "consolidate.csv");
    const double p = csv.back("p");
    EXPECT_LE(csv.back("q") / p, 0.02);
    for (const char* shear : {"sxy", "sxz", "syz"})
        EXPECT_LE(std::abs(csv.back(shear)) / p, 0.005) << shear;
    EXPECT_LE(stage(o).at("results").at("phases").back().at("equilibrium").at("anisotropy"),
              0.02);
    // Both phases are reported: mu_prep, then the test friction.
    const json& phases = stage(o).at("results").at("phases");
    ASSERT_EQ(phases.size(), 2u);
    EXPECT_EQ(phases[0].at("friction"), 0.1);
    EXPECT_EQ(phases[1].at("friction"), "test");
    // The sample report carries the generated grading.
    EXPECT_NEAR(o.summary.at("sample").at("grading").at("Cu").get<double>(), 1.5, 0.05);
}

TEST_F(Consolidation, ServoWallsReachP0Isotropically) {
    const std::string walls = grainlab::testing::servo_wall_cube("14 mm") + R"(
[sample.gas]
count = 500
grading = { d50 = "1.2 mm", cu = 1.5 }
)";
    const auto o = run("walls", materials + walls +
                                    grainlab::testing::consolidation_stage(
                                        0.1, 200000, grainlab::testing::Loader::servo_walls));
    expect_isotropic_at(o, "walls", 1e5);
}

// Servo caps given as "auto" (lab/automatic_speeds.hpp): the cell's rate and the walls'
// speeds are set from the consolidation's inertia number at p0, with the sample's d50 and
// density, reported in the results, and the sample still reaches p0 isotropically.
TEST_F(Consolidation, AutomaticCapsFollowTheInertiaNumberAndReachP0) {
    std::string cell = consolidation("friction = 0.1\ninertia_number = 2e-2\n");
    cell.replace(cell.find("\"40 /s\""), 7, "\"auto\"");
    const auto c = run("cell_auto", materials + periodic_sample(500, 14, narrow_grading) + cell);
    expect_isotropic_at(c, "cell_auto", 1e5);
    const double d50 = c.summary.at("sample").at("grading").at("d50").get<double>();
    const double rate = 2e-2 * std::sqrt(1e5 / 2670.0) / d50;  // about 102 /s
    const json& speeds = stage(c).at("results").at("automatic_speeds");
    EXPECT_NEAR(speeds.at("cell").get<double>(), rate, 1e-9 * rate) << speeds;

    const std::string walls =
        grainlab::testing::servo_wall_cube("14 mm", R"({ stress = "100 kPa", max_speed = "auto" })") +
        "\n[sample.gas]\ncount = 500\ngrading = { d50 = \"1.2 mm\", cu = 1.5 }\n";
    const auto w = run("walls_auto", materials + walls +
                                         grainlab::testing::consolidation_stage(
                                             0.1, 200000, grainlab::testing::Loader::servo_walls));
    expect_isotropic_at(w, "walls_auto", 1e5);
    const json& caps = stage(w).at("results").at("automatic_speeds");
    ASSERT_EQ(caps.size(), 3u) << caps;
    const double d50_walls = w.summary.at("sample").at("grading").at("d50").get<double>();
    for (const char* wall : {"maxx", "maxy", "maxz"}) {
        // The gas fills the cube: the sample's extent is the cube's side, less the gaps at
        // the walls (under a grain's diameter each).
        const double speed = caps.at(wall).get<double>();
        const double per_length = 1e-2 * std::sqrt(1e5 / 2670.0) / d50_walls;  // 1/s
        EXPECT_LT(speed, per_length * 14e-3) << wall;
        EXPECT_GT(speed, per_length * (14e-3 - 4 * d50_walls)) << wall;
    }
}

TEST_F(Consolidation, LowerPreparationFrictionGivesADenserSample) {
    double previous = 0.0;
    for (double mu : {0.3, 0.2, 0.1, 0.0}) {
        const std::string name = "mu" + std::to_string(static_cast<int>(mu * 10));
        const auto o = run(name, materials + periodic_sample(500, 14, narrow_grading) +
                                     consolidation("friction = " + std::to_string(mu) + "\n"));
        ASSERT_EQ(o.status, 0) << o.log;
        const double e = stage(o).at("void_ratio").get<double>();
        if (mu < 0.3) {
            EXPECT_LT(e, previous) << "mu_prep " << mu;
        }
        previous = e;
    }
}

TEST_F(Consolidation, TargetVoidRatioIsHitWithinTolerance) {
    // The range starts above 0: a frictionless sample is slow to come to rest.
    const auto o = run("target", materials + periodic_sample(2000, 18, narrow_grading) +
                                     consolidation("target_void_ratio = 0.62\n"
                                                   "friction_range = [0.05, 0.3]\n"));
    ASSERT_EQ(o.status, 0) << o.log;
    const json& results = stage(o).at("results");
    EXPECT_NEAR(stage(o).at("void_ratio").get<double>(), 0.62, 0.005);
    EXPECT_NEAR(results.at("void_ratio").get<double>(), 0.62, 0.005);
    EXPECT_GE(results.at("trials").size(), 2u);  // the ends of the range, at least
    EXPECT_GT(results.at("friction_prep").get<double>(), 0.05);
    EXPECT_LT(results.at("friction_prep").get<double>(), 0.3);
}

TEST_F(Consolidation, TargetDenserThanRandomClosePackingIsRefused) {
    const auto o = run("rcp", std::string(materials) +
                                  periodic_sample(500, 14, R"({ diameter = "1.2 mm" })") +
                                  consolidation("target_void_ratio = 0.40\n"
                                                "friction_range = [0, 0.3]\n"));
    EXPECT_EQ(o.status, 2) << o.log;
    EXPECT_NE(o.log.find("target_void_ratio: expected a void ratio this grading reaches"),
              std::string::npos)
        << o.log;
    EXPECT_NE(o.log.find("gives e from"), std::string::npos) << o.log;
    EXPECT_EQ(o.summary.at("status"), "failed");
}

}  // namespace
