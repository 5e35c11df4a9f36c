// Issue 21, the 2D mode's first steps through the binary: 2,400 discs of unit thickness
// ([simulation] dimension = 2) settle under gravity between a floor and two side walls, then a
// lid comes down on them. The files are byte-identical with 1 and 2 threads; every disc stays
// in the plane (z = 0 in the particle files); the sample's solid volume is its area over the
// unit thickness; the series' p and q are the plane's; the balance error of the settling falls
// as the square of the step, as in 3D; 3D-only input is refused naming the key; and a random
// gas of discs lies in the plane without overlaps.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/planar_mold.hpp"
#include "support/scratch_dir.hpp"
#include "support/series_csv.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double mm = 1e-3;

// The discs on the mold's floor, the lid 11.5 mm above them once settled.
const std::string scenario = grainlab::testing::planar_mold("54 mm") + R"([sample]
csv = "discs.csv"
[[stages]]
name = "settle"
steps = 4000
output_interval = 500
[[stages]]
name = "press"
steps = 6000
output_interval = 500
wall_velocity = { lid = [0, "-0.11 m/s", 0] }
)";

// 60 x 40 discs of radius 0.4 to 0.6 mm on a 1.3 mm grid above the floor, at rest.
std::string disc_csv(double& area) {
    std::mt19937_64 random(9);
    std::uniform_real_distribution<double> radius(0.4 * mm, 0.6 * mm);
    std::ostringstream csv;
    csv << "x,y,z,r\n";
    area = 0.0;
    for (int row = 0; row < 40; ++row)
        for (int column = 0; column < 60; ++column) {
            const double r = radius(random);
            area += std::numbers::pi * r * r;
            csv << std::setprecision(17) << (1.0 + 1.3 * column) * mm << ',' << (1.0 + 1.3 * row) * mm << ",0," << r
                << '\n';
        }
    return csv.str();
}

// `from` in `in` replaced by `to` (the scenario above made into another).
void replace(std::string& in, const std::string& from, const std::string& to) {
    in.replace(in.find(from), from.size(), to);
}

class TwoDimensions : public grainlab::testing::ScratchDirTest {
  protected:
    int run(const std::string& file, const std::string& out, int threads) {
        const std::string command = "cd \"" + dir_.string() + "\" && \"" GRAINLAB_BINARY
                                    "\" run " + file + " --no-report -o " + out + " --threads " +
                                    std::to_string(threads) + " 2>" + out + ".log";
        const int raw = std::system(command.c_str());
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }
};

TEST_F(TwoDimensions, DiscsSettleAndArePressedInThePlaneAlikeOnAnyThreadCount) {
    double area = 0.0;
    write("discs.csv", disc_csv(area));
    write("discs.toml", scenario);
    ASSERT_EQ(run("discs.toml", "one", 1), 0) << slurp(dir_ / "one.log");
    ASSERT_EQ(run("discs.toml", "two", 2), 0) << slurp(dir_ / "two.log");
    for (const auto& e : fs::directory_iterator(dir_ / "one")) {
        const std::string name = e.path().filename();
        SCOPED_TRACE(name);
        EXPECT_TRUE(slurp(dir_ / "one" / name) == slurp(dir_ / "two" / name));
    }
    const json summary = json::parse(slurp(dir_ / "one" / "summary.json"));
    EXPECT_NEAR(summary.at("sample").at("solid_volume").get<double>(), area * 1.0, 1e-12 * area);
    // The discs fall onto each other, a collision-dominated settling whose balance error is
    // the integrator's second-order truncation (3e-3 of the gravity work at the default step,
    // as a violent release in 3D: docs/theory/energy-ledger.md): halving the step quarters it,
    // which nothing booked to first order only would do.
    const auto settle_error = [](const json& s) {
        return s.at("stages").at(0).at("results").at("energy").at("energy_error_rel").get<double>();
    };
    ASSERT_EQ(run("discs.toml --set simulation.time_step_safety=0.1 --set stages[0].steps=8000 "
                  "--set stages[1].steps=10",
                  "half", 1),
              0)
        << slurp(dir_ / "half.log");
    const json half = json::parse(slurp(dir_ / "half" / "summary.json"));
    EXPECT_NEAR(settle_error(summary) / settle_error(half), 4.0, 1.0);
    // In the plane: every z, v_z and spin about x and y of the saved particles is 0
    // (columns x,y,z,r,vx,vy,vz,wx,wy,wz,material).
    std::istringstream particles(slurp(dir_ / "one" / "sample-press.csv"));
    std::string line;
    std::getline(particles, line);
    ASSERT_EQ(line.rfind("x,y,z,r,vx,vy,vz,wx,wy,wz,", 0), 0u) << line;
    std::size_t count = 0;
    for (; std::getline(particles, line); ++count) {
        std::vector<std::string> cell;
        std::istringstream row(line);
        for (std::string c; std::getline(row, c, ',');) cell.push_back(c);
        ASSERT_EQ(cell.size(), 11u);
        for (int k : {2, 6, 7, 8}) ASSERT_EQ(cell[k], "0") << line;
    }
    EXPECT_EQ(count, 2400u);
    // The series' p and q are the plane's: (sxx + syy)/2 and s1 - s2 (two-dimensions.md).
    const grainlab::testing::SeriesCsv press(dir_ / "one" / "press.csv");
    const double sxx = press.back("sxx"), syy = press.back("syy"), sxy = press.back("sxy");
    ASSERT_GT(sxx + syy, 0.0);
    EXPECT_NEAR(press.back("p"), 0.5 * (sxx + syy), 1e-12 * (sxx + syy));
    EXPECT_NEAR(press.back("q"), std::hypot(sxx - syy, 2 * sxy), 1e-9 * (sxx + syy));
    EXPECT_EQ(press.back("szz"), 0.0);
    EXPECT_NEAR(summary.at("stages").at(1).at("p").get<double>(), press.back("p"), 1e-9 * press.back("p"));
    // The lid came down onto the settled discs: the press did work on them.
    EXPECT_GT(summary.at("stages").at(1).at("results").at("energy").at("ledger").at("W_boundary").get<double>(), 0.0);
}

TEST_F(TwoDimensions, ThreeDimensionalInputIsRefusedNamingTheKey) {
    double area = 0.0;
    write("discs.csv", disc_csv(area));
    struct Case {
        std::string from, to, expected;
    };
    const std::vector<Case> cases{
        {"gravity = [0, \"-9.81 m/s2\", 0]", "gravity = [0, 0, \"-9.81 m/s2\"]",
         "simulation.gravity: expected a gravity in the x-y plane in 2D"},
        {"csv = \"discs.csv\"", "csv = \"tilted.csv\"", "tilted.csv:2: a 2D sample lies in the x-y plane: expected z = 0"},
        {"normal = [1, 0, 0]", "normal = [1, 0, 1]", "wall 'left': a wall of a 2D sample is a line in the x-y plane"},
        {"wall_velocity = { lid = [0, \"-0.11 m/s\", 0] }",
         "protocol = \"drained_triaxial\"\nloading = { confining = \"1 kPa\", "
         "axial_strain_rate = \"1 /s\" }\nwork_equations = {}",
         "stages[1].work_equations: expected no [stages.work_equations] in 2D"},
    };
    write("tilted.csv", "x,y,z,r\n0.001,0.001,0.0005,0.0005\n");
    for (std::size_t k = 0; k < cases.size(); ++k) {
        SCOPED_TRACE(cases[k].expected);
        std::string text = scenario;
        const auto at = text.find(cases[k].from);
        ASSERT_NE(at, std::string::npos);
        text.replace(at, cases[k].from.size(), cases[k].to);
        const std::string name = "bad" + std::to_string(k);
        write(name + ".toml", text);
        EXPECT_EQ(run(name + ".toml", name, 1), 2);
        EXPECT_NE(slurp(dir_ / (name + ".log")).find(cases[k].expected), std::string::npos)
            << slurp(dir_ / (name + ".log"));
    }
}

// A random gas of discs in the plane: at z = 0 with velocities in the plane of the given
// speed, no two overlapping, the solid volume their areas over the unit thickness; a graded
// gas is refused in 2D so far, naming the key.
TEST_F(TwoDimensions, ARandomGasOfDiscsLiesInThePlane) {
    std::string text = scenario;
    replace(text, "[sample]\ncsv = \"discs.csv\"",
                 "[sample.gas]\ncount = 500\nradius_min = \"0.4 mm\"\nradius_max = \"0.6 mm\"\n"
                 "speed = \"0.1 m/s\"\nregion_min = [0, 0, \"-1 mm\"]\nregion_max = [\"80 mm\", \"50 mm\", \"1 mm\"]");  // z ignored
    replace(text, "steps = 4000", "steps = 1");
    write("gas.toml", text);
    ASSERT_EQ(run("gas.toml --set stages[1].steps=1", "gas", 1), 0) << slurp(dir_ / "gas.log");
    std::istringstream particles(slurp(dir_ / "gas" / "sample-settle.csv"));
    std::string line;
    std::getline(particles, line);
    std::vector<std::array<double, 3>> discs;  // x, y, r
    double area = 0.0;
    while (std::getline(particles, line)) {
        std::vector<double> v;
        std::istringstream row(line);
        for (std::string c; std::getline(row, c, ',') && v.size() < 10;) v.push_back(std::stod(c));
        ASSERT_EQ(v[2], 0.0);  // z
        ASSERT_EQ(v[6], 0.0);  // v_z
        EXPECT_NEAR(std::hypot(v[4], v[5]), 0.1, 1e-3) << line;  // one step of gravity later
        discs.push_back({v[0], v[1], v[3]});
        area += std::numbers::pi * v[3] * v[3];
    }
    ASSERT_EQ(discs.size(), 500u);
    for (std::size_t i = 0; i < discs.size(); ++i)
        for (std::size_t j = i + 1; j < discs.size(); ++j)
            ASSERT_GE(std::hypot(discs[i][0] - discs[j][0], discs[i][1] - discs[j][1]),
                      discs[i][2] + discs[j][2] - 1e-9 * mm)
                << i << " " << j;
    const json summary = json::parse(slurp(dir_ / "gas" / "summary.json"));
    EXPECT_NEAR(summary.at("sample").at("solid_volume").get<double>(), area, 1e-9 * area);

    std::string graded = text;
    replace(graded, "radius_min = \"0.4 mm\"\nradius_max = \"0.6 mm\"",
            "grading = { d50 = \"1 mm\", cu = 1.5 }");
    write("graded.toml", graded);
    EXPECT_EQ(run("graded.toml", "graded", 1), 2);
    EXPECT_NE(slurp(dir_ / "graded.log").find("sample.gas.grading: expected a 2D gas of count and "
                                              "radius_min, radius_max"),
              std::string::npos)
        << slurp(dir_ / "graded.log");
}

// A consolidation by servo walls in 2D: a gas of 400 discs loaded by the right wall and the
// lid to 1 kPa (1 kN/m over the unit thickness; overlaps of about 2 % of a radius with these
// discs' 1e5 N/m) reaches the plane's p' within 1 % with
// sxx and syy within 2 % of each other, as in 3D (tests/verification/consolidation_test.cpp);
// its void ratio is that of areas.
TEST_F(TwoDimensions, ServoWallsConsolidateTheDiscsInThePlane) {
    std::string text = scenario;
    replace(text, "[sample]\ncsv = \"discs.csv\"",
            "[sample.gas]\ncount = 400\nradius_min = \"1.5 mm\"\nradius_max = \"2 mm\"\n"
            "region_min = [0, 0, \"-1 mm\"]\nregion_max = [\"80 mm\", \"120 mm\", \"1 mm\"]");
    replace(text, "gravity = [0, \"-9.81 m/s2\", 0]\n", "");
    replace(text, "point = [0, \"54 mm\", 0]", "point = [0, \"120 mm\", 0]");
    replace(text, "point = [\"80 mm\", 0, 0]\nnormal = [-1, 0, 0]\nmaterial = \"wall\"",
            "point = [\"80 mm\", 0, 0]\nnormal = [-1, 0, 0]\nmaterial = \"wall\"\n"
            "servo = { stress = \"1 kPa\", max_speed = \"auto\" }");
    replace(text, "normal = [0, -1, 0]\nmaterial = \"wall\"",
            "normal = [0, -1, 0]\nmaterial = \"wall\"\nservo = { stress = \"1 kPa\", max_speed = \"auto\" }");
    text = text.substr(0, text.find("[[stages]]")) +
           "[[stages]]\nname = \"consolidate\"\nsteps = 300000\noutput_interval = 1000\n"
           "[stages.consolidate]\npressure = \"1 kPa\"\nfriction = 0.1\n";
    write("consolidate.toml", text);
    ASSERT_EQ(run("consolidate.toml", "consolidate", 1), 0) << slurp(dir_ / "consolidate.log");
    const grainlab::testing::SeriesCsv csv(dir_ / "consolidate" / "consolidate.csv");
    const double p = csv.back("p");
    EXPECT_NEAR(p / 1e3, 1.0, 0.01);
    EXPECT_NEAR(p, 0.5 * (csv.back("sxx") + csv.back("syy")), 1e-9 * p);
    for (const char* axis : {"sxx", "syy"}) EXPECT_NEAR(csv.back(axis) / p, 1.0, 0.02) << axis;
    // The void ratio of areas: the box between the walls over the discs' area.
    const json summary = json::parse(slurp(dir_ / "consolidate" / "summary.json"));
    const double width = csv.back("wall_right_position") * -1.0;  // n . point, n = -x
    const double height = csv.back("wall_lid_position") * -1.0;
    const double solids = summary.at("sample").at("solid_volume").get<double>();
    EXPECT_NEAR(csv.back("void_ratio"), width * height / solids - 1.0, 1e-9);
}

// The periodic cell of the plane (periodic along x and y; z, the unit thickness, is held):
// 400 discs consolidated to 1 kPa reach the plane's p' within 1 % and are isotropic in the
// full in-plane tensor (q / p' below 2 %, the shear stress servoed to zero too), with the
// stresses averaged over the cell's area times the unit thickness, whatever the box's z.
TEST_F(TwoDimensions, ThePeriodicCellConsolidatesTheDiscsInThePlane) {
    const std::string text = R"(
[simulation]
dimension = 2
law = "linear"
seed = 3
[damping]
local = 0.3
[[materials]]
name = "grain"
density = "1000 kg/m3"
normal_stiffness = "1e5 N/m"
shear_stiffness = "1e5 N/m"
friction = 0.5
[box]
min = [0, 0, "-5 mm"]
max = ["100 mm", "100 mm", "5 mm"]
periodic = [true, true, false]
[sample.gas]
count = 400
radius_min = "1.5 mm"
radius_max = "2 mm"
[[stages]]
name = "consolidate"
steps = 300000
output_interval = 1000
[stages.cell]
max_strain_rate = "auto"
[stages.consolidate]
pressure = "1 kPa"
friction = 0.1
)";
    write("cell.toml", text);
    ASSERT_EQ(run("cell.toml", "cell", 1), 0) << slurp(dir_ / "cell.log");
    const grainlab::testing::SeriesCsv csv(dir_ / "cell" / "consolidate.csv");
    const double p = csv.back("p");
    EXPECT_NEAR(p / 1e3, 1.0, 0.01);
    EXPECT_LT(csv.back("q") / p, 0.02);
    EXPECT_EQ(csv.back("eps_z"), 0.0);  // the thickness held
    const json summary = json::parse(slurp(dir_ / "cell" / "summary.json"));
    EXPECT_GT(summary.at("stages").at(0).at("results").at("automatic_speeds").at("cell").get<double>(), 0.0);
}

}  // namespace
