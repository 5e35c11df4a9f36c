// `grainlab run --threads N` gives the same output files, byte for byte, whatever N: a
// periodic Hertz gas large enough for the parallel loops to split the work (several pair
// chunks, several particle chunks), with contact dashpots, local damping and a stress-servo
// cell stage.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

const char* parallel_gas = R"(
[simulation]
law = "hertz_mindlin"
seed = 5
[damping]
local = 0.1
[[materials]]
name = "sand"
density = "2650 kg/m3"
shear_modulus = "1 GPa"
poisson_ratio = 0.2
friction = 0.3
restitution = 0.5
[box]
min = [0, 0, 0]
max = ["18 mm", "18 mm", "18 mm"]
[sample.gas]
count = 3000
radius_min = "0.4 mm"
radius_max = "0.6 mm"
speed = "2 m/s"
[[stages]]
name = "gas"
steps = 200
output_interval = 50
[[stages]]
name = "squeeze"
steps = 200
output_interval = 50
[stages.cell]
x = { stress = "100 kPa" }
y = { stress = "100 kPa" }
z = { strain_rate = "20 /s" }
max_strain_rate = "50 /s"
)";

class CliThreads : public grainlab::testing::ScratchDirTest {
  protected:
    int run(const std::string& out, int threads) {
        const std::string command = "cd \"" + dir_.string() +
                                    "\" && \"" GRAINLAB_BINARY "\" run gas.toml --no-report -o " +
                                    out + " --threads " + std::to_string(threads) + " 2>" + out + ".log";
        const int raw = std::system(command.c_str());
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    }
};

TEST_F(CliThreads, OneAndTwoThreadsWriteIdenticalFiles) {
    write("gas.toml", parallel_gas);
    ASSERT_EQ(run("one", 1), 0) << slurp(dir_ / "one.log");
    ASSERT_EQ(run("two", 2), 0) << slurp(dir_ / "two.log");
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_ / "one")) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    // Time series, particle files, saved states, the summary and the folder's (empty) lock
    // file; the report is left out (its figures carry the plotting library's metadata).
    const std::vector<std::string> expected{
        ".grainlab-lock",     "checkpoint-start.state", "gas.csv",
        "sample-gas.csv",     "sample-gas.state",       "sample-squeeze.csv",
        "sample-squeeze.state", "squeeze.csv",          "summary.json"};
    ASSERT_EQ(names, expected);
    for (const auto& name : names) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(fs::exists(dir_ / "two" / name));
        EXPECT_TRUE(slurp(dir_ / "one" / name) == slurp(dir_ / "two" / name));
    }
}

// The same with a third stage that shears the cell in xy and yz (a tilt in z, across the
// layers the pair chunks are cut from) under the stress servo.
const std::string sheared_gas = std::string(parallel_gas) + R"(
[[stages]]
name = "shear"
steps = 300
output_interval = 50
[stages.cell]
x = { stress = "100 kPa" }
y = { stress = "100 kPa" }
z = { stress = "100 kPa" }
xy = { strain_rate = "200 /s" }
yz = { strain_rate = "-100 /s" }
max_strain_rate = "50 /s"
)";

TEST_F(CliThreads, OneAndTwoThreadsWriteIdenticalFilesWhileShearing) {
    write("gas.toml", sheared_gas);
    ASSERT_EQ(run("one", 1), 0) << slurp(dir_ / "one.log");
    ASSERT_EQ(run("two", 2), 0) << slurp(dir_ / "two.log");
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_ / "one")) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    ASSERT_TRUE(std::find(names.begin(), names.end(), "shear.csv") != names.end());
    for (const auto& name : names) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(fs::exists(dir_ / "two" / name));
        EXPECT_TRUE(slurp(dir_ / "one" / name) == slurp(dir_ / "two" / name));
    }
    // The cell did shear: gamma_xy grows at 200 /s between the stage's first and last rows.
    std::istringstream series(slurp(dir_ / "one" / "shear.csv"));
    std::string header, first_row, line, last;
    std::getline(series, header);
    std::getline(series, first_row);
    while (std::getline(series, line)) last = line;
    auto fields = [](const std::string& row) {
        std::vector<std::string> out;
        std::istringstream in(row);
        for (std::string f; std::getline(in, f, ',');) out.push_back(f);
        return out;
    };
    const auto columns = fields(header), first = fields(first_row), final = fields(last);
    auto change = [&](const char* name) {
        const auto k = std::size_t(std::find(columns.begin(), columns.end(), name) - columns.begin());
        return std::stod(final.at(k)) - std::stod(first.at(k));
    };
    const double gamma = change("gamma_xy");
    EXPECT_GT(gamma, 0.0);
    EXPECT_NEAR(gamma, 200.0 * change("time"), 1e-9 * gamma);
    EXPECT_NEAR(change("gamma_yz"), -0.5 * gamma, 1e-9 * gamma);
}

TEST_F(CliThreads, ThreadCountMustBePositive) {
    write("gas.toml", parallel_gas);
    EXPECT_EQ(run("zero", 0), 2);
}

}  // namespace
