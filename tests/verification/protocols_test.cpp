// Issue 5, tests 1-3: laboratory protocols through the binary on samples of a few hundred
// spheres. Drained triaxial compression: a dense sample (mu_prep = 0) contracts, then
// dilates; a loose one (mu_prep = 0.3) contracts; the confining stress holds within 1% and
// the stage's energy balance closes within 1e-5 of its boundary work. The oedometer keeps
// the lateral strain at zero exactly; the undrained test keeps the volume within 1e-6. A
// cube of servo walls runs the drained test too.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace {

using json = nlohmann::json;
using Row = std::map<std::string, double>;

const std::string materials = grainlab::testing::soft_sand_scenario_head();

const std::string cell = R"(
[box]
min = [0, 0, 0]
max = ["14 mm", "14 mm", "14 mm"]

[sample.gas]
count = 500
grading = { d50 = "1.2 mm", cu = 1.5 }
)";

std::string consolidate(double mu_prep) {
    return R"(
[[stages]]
name = "consolidate"
steps = 200000
output_interval = 500
[stages.cell]
max_strain_rate = "40 /s"
[stages.consolidate]
pressure = "100 kPa"
friction = )" + std::to_string(mu_prep) + "\n";
}

// An axial test along z at `rate` (4 /s: inertia number about 8e-4 at 100 kPa) to `strain`.
std::string axial(const std::string& protocol, double strain, const std::string& rate = "4 /s") {
    return "\n[[stages]]\nname = \"shear\"\nprotocol = \"" + protocol +
           "\"\nsteps = 400000\noutput_interval = 500\n[stages.loading]\n" +
           (protocol == "drained_triaxial" ? "confining = \"100 kPa\"\n" : "") +
           "axial_strain_rate = \"" + rate + "\"\n[stages.stop]\naxial_strain = " + std::to_string(strain) +
           "\n";
}

class Protocols : public grainlab::testing::ScratchDirTest {
  protected:
    // Runs the scenario; returns the rows of its shear stage.
    std::vector<Row> run(const std::string& name, const std::string& scenario) {
        write(name + ".toml", scenario);
        EXPECT_EQ(grainlab::testing::run_grainlab(
                      dir_, "run --no-report " + name + ".toml -o " + name, name + ".log"),
                  0)
            << slurp(dir_ / (name + ".log"));
        summary = json::parse(slurp(dir_ / name / "summary.json"));
        std::ifstream csv(dir_ / name / "shear.csv");
        std::string header, line;
        std::getline(csv, header);
        std::vector<Row> rows;
        while (std::getline(csv, line)) {
            Row row;
            std::stringstream names(header), values(line);
            for (std::string n, v; std::getline(names, n, ',') && std::getline(values, v, ',');)
                row[n] = std::stod(v);
            rows.push_back(row);
        }
        return rows;
    }

    // The shear stage's balance error over its boundary work.
    static double stage_balance(const std::vector<Row>& rows) {
        return (rows.back().at("energy_error") - rows.front().at("energy_error")) /
               (rows.back().at("W_boundary") - rows.front().at("W_boundary"));
    }

    json summary;
};

// Volumetric strain since the start of the shear (contraction positive).
std::vector<double> volume_change(const std::vector<Row>& rows) {
    std::vector<double> v;
    for (const Row& r : rows) v.push_back(r.at("eps_v") - rows.front().at("eps_v"));
    return v;
}

TEST_F(Protocols, DenseSampleContractsThenDilatesLooseOneContracts) {
    const auto dense = run("dense", materials + cell + consolidate(0.0) + axial("drained_triaxial", 0.1));
    const auto loose = run("loose", materials + cell + consolidate(0.3) + axial("drained_triaxial", 0.1));
    for (const auto* rows : {&dense, &loose}) {
        for (std::size_t k = 1; k < rows->size(); ++k)
            for (const char* axis : {"sxx", "syy"})
                EXPECT_NEAR((*rows)[k].at(axis) / 1e5, 1.0, 0.01) << axis << " row " << k;
        EXPECT_LT(std::abs(stage_balance(*rows)), 1e-5);
        EXPECT_GT(rows->back().at("q"), 0.5 * 1e5);  // a deviator built up
    }
    const auto vd = volume_change(dense), vl = volume_change(loose);
    const double dense_max = *std::max_element(vd.begin(), vd.end());
    EXPECT_GT(dense_max, 0.0);               // initial contraction
    EXPECT_LT(vd.back(), dense_max - 0.01);  // then dilation by more than 1%
    EXPECT_LT(vd.back(), 0.0);               // net dilation
    EXPECT_GT(vl.back(), 0.0);               // the loose sample ends contracted
    EXPECT_GT(vl.back(), vd.back() + 0.01);
}

TEST_F(Protocols, OedometerKeepsLateralStrainAtZero) {
    const auto rows = run("oedometer", materials + cell + consolidate(0.1) + axial("oedometer", 0.03));
    for (const Row& r : rows) {
        EXPECT_EQ(r.at("eps_x"), rows.front().at("eps_x"));  // to the last bit
        EXPECT_EQ(r.at("eps_y"), rows.front().at("eps_y"));
    }
    EXPECT_GT(rows.back().at("szz"), rows.back().at("sxx"));  // K0 < 1 in loading
    EXPECT_LT(std::abs(stage_balance(rows)), 1e-5);
}

TEST_F(Protocols, UndrainedTestKeepsTheVolume) {
    const auto rows =
        run("undrained", materials + cell + consolidate(0.1) + axial("undrained_triaxial", 0.05));
    for (const Row& r : rows) EXPECT_LT(std::abs(r.at("eps_v") - rows.front().at("eps_v")), 1e-6);
    const json& results = summary.at("stages").at(1).at("results");
    EXPECT_LT(std::abs(results.at("volume_change_rel").get<double>()), 1e-6);
    EXPECT_TRUE(results.contains("excess_pore_pressure_Pa"));
    EXPECT_LT(std::abs(stage_balance(rows)), 1e-5);
}

TEST_F(Protocols, CubeOfServoWallsRunsADrainedTest) {
    const std::string walls = grainlab::testing::servo_wall_cube("14 mm");
    const std::string gas = "\n[sample.gas]\ncount = 500\ngrading = { d50 = \"1.2 mm\", cu = 1.5 }\n";
    // Slower than in the cell: the walls' stress departs from the Love-Weber stress by the
    // particles' inertia, about 1.2% at 2 /s on this sample.
    std::string stages = consolidate(0.1) + axial("drained_triaxial", 0.03, "1 /s");
    stages.replace(stages.find("[stages.cell]\nmax_strain_rate = \"40 /s\"\n"), 40, "");
    const auto rows = run("cube", materials + walls + gas + stages);
    // The walls' stress is noisy row to row on 500 spheres: judged on the mean of the test.
    double sx = 0.0, sy = 0.0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
        sx += rows[k].at("sxx");
        sy += rows[k].at("syy");
        EXPECT_NEAR(rows[k].at("sxx") / 1e5, 1.0, 0.05);
    }
    EXPECT_NEAR(sx / (rows.size() - 1) / 1e5, 1.0, 0.01);
    EXPECT_NEAR(sy / (rows.size() - 1) / 1e5, 1.0, 0.01);
    EXPECT_GT(rows.back().at("szz"), 1.2e5);
    EXPECT_LT(std::abs(stage_balance(rows)), 1e-5);
}

}  // namespace
