// `grainlab run` end to end on tiny scenarios: the time-series columns and rows, the
// summary and its agreement with the last row, byte-identical repeat runs, the CSV sample
// path and its final-state file, and a numerical blow-up (exit 3, nothing looks complete).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grainlab/io/particle_csv.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

class CliRun : public grainlab::testing::ScratchDirTest {
  protected:
    // Runs `grainlab run NAME.toml -o OUT` in the scratch folder; returns the exit status.
    int run(const std::string& scenario, const std::string& out) {
        const std::string command = "cd \"" + dir_.string() + "\" && \"" GRAINLAB_BINARY "\" run " +
                                    scenario + " --no-report -o " + out + " 2>" + out + ".log";
        const int raw = std::system(command.c_str());
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }

    std::vector<std::vector<std::string>> table(const fs::path& csv) {
        std::vector<std::vector<std::string>> rows;
        std::ifstream in(dir_ / csv);
        for (std::string line; std::getline(in, line);) {
            std::vector<std::string> cells;
            std::stringstream s(line);
            for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
            rows.push_back(cells);
        }
        return rows;
    }
};

// An elastic, frictional Hertz gas in a fully periodic box: stresses are reported.
const char* periodic_gas = R"(
[simulation]
law = "hertz_mindlin"
seed = 11
[[materials]]
name = "sand"
density = "2650 kg/m3"
shear_modulus = "29 GPa"
poisson_ratio = 0.2
friction = 0.3
[box]
min = [0, 0, 0]
max = ["8 mm", "8 mm", "8 mm"]
[sample.gas]
count = 60
radius_min = "0.4 mm"
radius_max = "0.6 mm"
speed = "2 m/s"
[[stages]]
name = "first"
steps = 300
output_interval = 100
[[stages]]
name = "second"
steps = 250
output_interval = 100
)";

TEST_F(CliRun, WritesTheColumnsRowsAndSummaryOfEachStage) {
    write("gas.toml", periodic_gas);
    ASSERT_EQ(run("gas.toml", "out"), 0) << slurp(dir_ / "out.log");

    const std::vector<std::string> columns{"step",
                                           "time",
                                           "axial_strain",
                                           "eps_x",
                                           "eps_y",
                                           "eps_z",
                                           "eps_v",
                                           "eps_q",
                                           "sxx",
                                           "syy",
                                           "szz",
                                           "sxy",
                                           "sxz",
                                           "syz",
                                           "p",
                                           "q",
                                           "eta",
                                           "void_ratio",
                                           "Z",
                                           "Zm",
                                           "sliding_fraction",
                                           "W_boundary",
                                           "W_gravity",
                                           "E_kin_t",
                                           "E_kin_r",
                                           "E_strain_n",
                                           "E_strain_t",
                                           "E_friction",
                                           "E_damp_local",
                                           "E_damp_viscous",
                                           "E_damp_contact",
                                           "W_growth",
                                           "E_removed",
                                           "W_tangential_stiffness",
                                           "energy_error",
                                           "W_distortional",
                                           "W_volumetric",
                                           "inertia_number",
                                           "fabric_dev",
                                           "fabric_dev_sliding",
                                           "fabric_1",
                                           "fabric_2",
                                           "fabric_3",
                                           "fabric_sliding_1",
                                           "fabric_sliding_2",
                                           "fabric_sliding_3",
                                           "rose_cv",
                                           "rose_cv_dissipation",
                                           "gamma_xy",
                                           "gamma_xz",
                                           "gamma_yz",
                                           "axial_strain_cumulative",
                                           "eps_v_cumulative"};
    const auto first = table("out/first.csv"), second = table("out/second.csv");
    ASSERT_EQ(first.size(), 1u + 4u);   // header + steps 0, 100, 200, 300
    ASSERT_EQ(second.size(), 1u + 4u);  // header + steps 300, 400, 500, 550 (the last step)
    EXPECT_EQ(first[0], columns);
    EXPECT_EQ(second[0], columns);
    const char* first_steps[] = {"0", "100", "200", "300"};
    const char* second_steps[] = {"300", "400", "500", "550"};
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(first[k + 1][0], first_steps[k]);
        EXPECT_EQ(second[k + 1][0], second_steps[k]);
        EXPECT_EQ(first[k + 1].size(), columns.size());
    }

    const json s = json::parse(slurp(dir_ / "out/summary.json"));
    EXPECT_EQ(s.at("status"), "complete");
    EXPECT_EQ(s.at("grainlab_version"), GRAINLAB_VERSION);
    EXPECT_EQ(s.at("law"), "hertz_mindlin");
    // The material echo holds the Hertz constants, not the linear law's defaults.
    const json& sand = s.at("materials").at(0);
    EXPECT_EQ(sand.at("shear_modulus"), 29e9);
    EXPECT_FALSE(sand.contains("normal_stiffness"));
    EXPECT_FALSE(sand.contains("shear_stiffness"));
    EXPECT_EQ(s.at("particle_count"), 60);
    EXPECT_EQ(s.at("time_step").at("mode"), "auto");
    EXPECT_DOUBLE_EQ(s.at("time_step").at("value").get<double>(),
                     0.2 * s.at("time_step").at("estimate").get<double>());
    EXPECT_EQ(s.at("scenario").at("sample").at("gas").at("speed"), "2 m/s");  // the echo
    ASSERT_EQ(s.at("stages").size(), 2u);
    const json& st = s.at("stages").at(1);
    EXPECT_EQ(st.at("name"), "second");
    EXPECT_EQ(st.at("steps"), 250);
    EXPECT_EQ(st.at("rows"), 4);
    const double dt = s.at("time_step").at("value").get<double>();
    EXPECT_NEAR(st.at("time").get<double>(), 250 * dt, 1e-12 * 250 * dt);

    // The summary's final ledger is the last row of the series, number for number.
    const auto& last = second.back();
    auto column = [&](const std::string& name) {
        return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                        columns.begin());
    };
    const std::size_t error = column("energy_error");
    for (std::size_t c = column("W_boundary"); c <= error; ++c)
        EXPECT_EQ(std::stod(last[c]), st.at("ledger").at(columns[c]).get<double>()) << columns[c];
    EXPECT_EQ(std::stod(last[column("Z")]), st.at("Z").get<double>());
    EXPECT_EQ(std::stod(last[column("p")]), st.at("p").get<double>());
    // energy_error_rel is the stage's own: the change of energy_error over the stage's rows
    // over the largest change of a ledger term; energy_error_rel_cumulative the run's,
    // energy_error over the largest ledger term. An elastic gas closes both.
    const auto& first_row = second[1];
    double largest_change = 0.0;
    for (std::size_t c = column("W_boundary"); c < error; ++c)
        largest_change =
            std::max(largest_change, std::abs(std::stod(last[c]) - std::stod(first_row[c])));
    const double stage_error = std::stod(last[error]) - std::stod(first_row[error]);
    EXPECT_DOUBLE_EQ(st.at("energy_error_stage").get<double>(), stage_error);
    EXPECT_DOUBLE_EQ(st.at("energy_error_rel").get<double>(),
                     largest_change > 0.0 ? stage_error / largest_change : 0.0);
    EXPECT_LT(std::abs(st.at("energy_error_rel").get<double>()), 1e-6);
    double largest = std::abs(st.at("ledger").at("initial_energy").get<double>());
    for (std::size_t c = column("W_boundary"); c < error; ++c)
        largest = std::max(largest, std::abs(std::stod(last[c])));
    EXPECT_DOUBLE_EQ(st.at("energy_error_rel_cumulative").get<double>(),
                     std::stod(last[error]) / largest);
    EXPECT_LT(std::abs(st.at("energy_error_rel_cumulative").get<double>()), 1e-6);
    EXPECT_GT(std::stod(last[column("E_kin_t")]), 0.0);  // still moving

    // Stress sanity: p = trace / 3 and the void ratio of 60 spheres in the box.
    const double p = std::stod(last[column("p")]);
    EXPECT_NEAR(p,
                (std::stod(last[column("sxx")]) + std::stod(last[column("syy")]) +
                 std::stod(last[column("szz")])) / 3,
                1e-12 * std::abs(p) + 1e-300);
    EXPECT_GT(std::stod(last[column("void_ratio")]), 5.0);
    EXPECT_EQ(std::stod(last[column("eps_v")]), 0.0);  // a fixed box does not strain
    // Nor does it book a work split or an inertia number (no strain rate).
    EXPECT_EQ(std::stod(last[column("W_distortional")]), 0.0);
    EXPECT_EQ(std::stod(last[column("W_volumetric")]), 0.0);
    EXPECT_EQ(std::stod(last[column("inertia_number")]), 0.0);
    const double fabric_dev = std::stod(last[column("fabric_dev")]);
    EXPECT_GE(fabric_dev, 0.0);
    EXPECT_LE(fabric_dev, 1.0);
    // A stage's results: the void ratios and its share of the ledger.
    const json& results = st.at("results");
    EXPECT_EQ(results.at("void_ratio_final").get<double>(), std::stod(last[column("void_ratio")]));
    EXPECT_EQ(results.at("energy").at("ledger").at("energy_error").get<double>(),
              std::stod(last[error]));
    EXPECT_FALSE(results.contains("E50_Pa"));  // a generic stage that does not shear
}

TEST_F(CliRun, SameScenarioAndSeedGiveIdenticalFiles) {
    write("gas.toml", periodic_gas);
    ASSERT_EQ(run("gas.toml", "a"), 0);
    ASSERT_EQ(run("gas.toml", "b"), 0);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_ / "a")) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    // The empty .grainlab-lock is the folder's lock (io/folder_lock.hpp).
    EXPECT_EQ(names, (std::vector<std::string>{".grainlab-lock", "checkpoint-start.state",
                                               "first.csv", "sample-first.csv", "sample-first.state",
                                               "sample-second.csv", "sample-second.state",
                                               "second.csv", "summary.json"}));
    for (const auto& name : names) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(fs::exists(dir_ / "b" / name));
        EXPECT_TRUE(slurp(dir_ / "a" / name) == slurp(dir_ / "b" / name));
    }
}

TEST_F(CliRun, CsvSampleInABoxOfWallsRoundTripsItsFinalState) {
    // Two spheres on a floor under gravity, one on a named material: no periodic box, so
    // no stress columns; a stage given as a time is rounded up to whole steps.
    write("pair.csv",
          "x,y,z,r,vx,vy,vz,material\n"
          "0,0,0.00101,0.001,0.01,0,0,sand\n"
          "0.003,0,0.00151,0.0015,0,0,0,1\n");
    write("pair.toml", R"(
[simulation]
law = "linear"
time_step = "1e-5 s"
gravity = [0, 0, -9.81]
[damping]
local = 0.2
[[materials]]
name = "sand"
density = 2650
friction = 0.5
normal_stiffness = "1e5 N/m"
shear_stiffness = "1e5 N/m"
[[materials]]
name = "glass"
density = 2500
friction = 0.2
normal_stiffness = 1e5
shear_stiffness = 1e5
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]
[sample]
csv = "pair.csv"
[[stages]]
name = "drop"
time = "0.95 ms"
output_interval = 40
)");
    ASSERT_EQ(run("pair.toml", "out"), 0) << slurp(dir_ / "out.log");
    const auto rows = table("out/drop.csv");
    ASSERT_GE(rows.size(), 2u);
    EXPECT_EQ(rows[0][2], "Z");  // step,time,Z,...
    // ...,energy_error,fabric_dev,fabric_dev_sliding, the six fabric eigenvalues and the two
    // rose c_v: no volume, so no inertia number.
    // The floor's seven columns close the row.
    EXPECT_EQ(rows[0].size(), 2u + 3u + 14u + 2u + 6u + 2u + 7u);  // the ledger has 14 columns
    EXPECT_EQ(rows[0][rows[0].size() - 8], "rose_cv_dissipation");
    EXPECT_EQ(rows[0].back(), "wall_floor_contacts");
    EXPECT_EQ(rows.back()[0], "95");  // 0.95 ms / 10 us
    EXPECT_EQ(rows.size(), 1u + 4u);  // 0, 40, 80, 95

    const auto particles = grainlab::io::read_particle_csv((dir_ / "out/sample-drop.csv").string());
    ASSERT_EQ(particles.size(), 2u);
    EXPECT_EQ(particles[0].radius, 0.001);
    EXPECT_EQ(particles[0].material, "sand");
    EXPECT_EQ(particles[1].material, "glass");
    EXPECT_LT(particles[0].position.z, 0.00101);  // it fell
    EXPECT_GT(particles[0].position.x, 0.0);      // and slid

    const json s = json::parse(slurp(dir_ / "out/summary.json"));
    EXPECT_EQ(s.at("time_step").at("mode"), "explicit");
    EXPECT_EQ(s.at("materials").at(2).at("name"), "sand_wall");  // the default wall material
    EXPECT_EQ(s.at("materials").at(2).at("friction"), 0.0);
    EXPECT_EQ(s.at("materials").at(0).at("normal_stiffness"), 1e5);  // the linear constants
    EXPECT_FALSE(s.at("materials").at(0).contains("shear_modulus"));
    EXPECT_FALSE(s.at("materials").at(0).contains("poisson_ratio"));
    EXPECT_FALSE(s.at("stages").at(0).contains("p"));
}

TEST_F(CliRun, NumericalBlowUpExitsWith3AndLeavesNothingComplete) {
    // Two spheres approaching at 100 m/s with a forced step 10x the estimate: the overlap
    // passes the failure threshold on the first step.
    write("crash.csv", "x,y,z,r,vx\n-0.00105,0,0,0.001,50\n0.00105,0,0,0.001,-50\n");
    write("crash.toml", R"(
[simulation]
law = "hertz_mindlin"
time_step = "1e-5 s"
force_time_step = true
[[materials]]
name = "sand"
density = 2650
shear_modulus = 29e9
poisson_ratio = 0.2
friction = 0.5
[sample]
csv = "crash.csv"
[[stages]]
name = "boom"
steps = 10
)");
    ASSERT_EQ(run("crash.toml", "out"), 3);
    const std::string log = slurp(dir_ / "out.log");
    EXPECT_NE(log.find("forced above the estimate"), std::string::npos) << log;
    EXPECT_NE(log.find("numerical failure"), std::string::npos) << log;
    EXPECT_NE(log.find("at step 1"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir_ / "out/boom.csv"));
    EXPECT_TRUE(fs::exists(dir_ / "out/boom.csv.partial"));
    const json s = json::parse(slurp(dir_ / "out/summary.json"));
    EXPECT_EQ(s.at("status"), "failed");
    EXPECT_EQ(s.at("exit_status"), 3);
    EXPECT_EQ(s.at("failed_stage"), "boom");
    EXPECT_EQ(s.at("stages").size(), 0u);
}

TEST_F(CliRun, CheckValidatesWithoutRunning) {
    write("gas.toml", periodic_gas);
    const std::string command =
        "cd \"" + dir_.string() + "\" && \"" GRAINLAB_BINARY "\" check gas.toml >check.txt 2>&1";
    const int raw = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 0);
    const std::string text = slurp(dir_ / "check.txt");
    EXPECT_NE(text.find("gas.toml: valid: 60 particles, hertz_mindlin law, 2 stages"),
              std::string::npos)
        << text;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST(Examples, EveryExampleScenarioIsValid) {
    std::size_t checked = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(GRAINLAB_SOURCE_DIR) / "examples")) {
        if (entry.path().extension() != ".toml") continue;
        SCOPED_TRACE(entry.path().string());
        // A campaign or calibration file is checked variant by variant (--plan); paper 000's
        // L9 has its infeasible row 1 (exit 4, tests/verification/campaign_test.cpp).
        std::ifstream in(entry.path());
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        const bool campaign = text.find("\n[campaign]") != std::string::npos;
        const bool calibration = text.find("\n[calibration]") != std::string::npos;
        const std::string command = "\"" GRAINLAB_BINARY "\" " +
                                    std::string(campaign      ? "campaign --plan \""
                                                : calibration ? "calibrate --plan \""
                                                              : "check \"") +
                                    entry.path().string() + "\" >/dev/null 2>&1";
        const int raw = std::system(command.c_str());
        ASSERT_TRUE(WIFEXITED(raw));
        if (entry.path().filename() == "paper000_L9.toml")
            EXPECT_EQ(WEXITSTATUS(raw), 4);
        else
            EXPECT_EQ(WEXITSTATUS(raw), 0);
        ++checked;
    }
    EXPECT_GE(checked, 3u);
}


// Issue 3, bad input: a servo with no contacts to measure. The only sphere flies away from
// the servo floor faster than the servo may follow; once the floor has moved farther than
// the particles and the wall extend, the run stops with status 2 naming the stage and the
// wall, and the summary says it failed.
TEST_F(CliRun, ServoThatNeverTouchesAParticleIsAnError) {
    write("fleeing.csv", "x,y,z,r,vz\n0.005,0.005,0.005,0.0005,2.0\n");
    write("fleeing.toml", R"(
[simulation]
law = "hertz_mindlin"

[[materials]]
name = "soft"
density = "2650 kg/m3"
shear_modulus = "1 MPa"
poisson_ratio = 0.2
friction = 0.3

[box]
min = [0, 0, 0]
max = ["10 mm", "10 mm", "10 mm"]
periodic = [true, true, false]

[sample]
csv = "fleeing.csv"

[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]
servo = { stress = "100 kPa", max_speed = "1 m/s" }

[[stages]]
name = "approach"
time = "0.1 s"
)");
    EXPECT_EQ(run("fleeing.toml", "out"), 2);
    const std::string log = slurp(dir_ / "out.log");
    EXPECT_NE(log.find("fleeing.toml: stages[0] ('approach'): servo wall 'floor' has moved"),
              std::string::npos)
        << log;
    const json summary = json::parse(slurp(dir_ / "out/summary.json"));
    EXPECT_EQ(summary.at("status"), "failed");
    EXPECT_FALSE(fs::exists(dir_ / "out/approach.csv"));
}

}  // namespace
