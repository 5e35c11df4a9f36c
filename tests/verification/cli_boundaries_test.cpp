// Issue 3, "configured from a scenario file": the examples that load a sample through its
// boundaries run end to end through the binary and reach their targets: the periodic cell's
// stress servo (500 kPa, then held while z is shortened) and a cube of six triangle-mesh
// walls with three servo faces (100 kPa). The last CSV row is checked against the targets.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The last row of a CSV time series, by column name.
std::map<std::string, double> last_row(const fs::path& csv) {
    std::ifstream in(csv);
    std::string header, line, last;
    std::getline(in, header);
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    std::map<std::string, double> row;
    std::stringstream names(header), values(last);
    std::string name, value;
    while (std::getline(names, name, ',') && std::getline(values, value, ','))
        row[name] = std::stod(value);
    return row;
}

fs::path run_example(const std::string& example) {
    const fs::path out = fs::temp_directory_path() /
                         ("grainlab-boundaries-" + std::to_string(getpid()) + "-" + example);
    fs::remove_all(out);
    const std::string command = "\"" GRAINLAB_BINARY "\" run \"" GRAINLAB_SOURCE_DIR
                                "/examples/" + example + ".toml\" --no-report -o \"" +
                                out.string() + "\" >/dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return out;
}

TEST(ScenarioBoundaries, PeriodicCellConsolidatesAndShears) {
    const fs::path out = run_example("periodic_triaxial");
    const auto consolidated = last_row(out / "consolidate.csv");
    for (const char* axis : {"sxx", "syy", "szz"})
        EXPECT_NEAR(consolidated.at(axis) / 5e5, 1.0, 0.01) << axis;
    const auto sheared = last_row(out / "shear.csv");
    EXPECT_NEAR(sheared.at("sxx") / 5e5, 1.0, 0.01);
    EXPECT_NEAR(sheared.at("syy") / 5e5, 1.0, 0.01);
    EXPECT_GT(sheared.at("szz"), 1.1 * 5e5);  // a deviator
    // The stage's own strain: 0.5 /s over its 40,000 steps (natural strain at a constant
    // natural strain rate), from 0 at its first row.
    std::ifstream summary_file(out / "summary.json");
    const auto summary = nlohmann::json::parse(summary_file);
    const double shear_time = summary.at("stages").at(1).at("time").get<double>();
    EXPECT_NEAR(sheared.at("eps_z") / (0.5 * shear_time), 1.0, 1e-6);  // -ln(1 - r dt) per step
    EXPECT_GT(sheared.at("axial_strain_cumulative"), sheared.at("eps_z"));  // and the consolidation's
    EXPECT_GT(sheared.at("W_boundary"), consolidated.at("W_boundary"));
    fs::remove_all(out);
}

TEST(ScenarioBoundaries, CubeOfMeshWallsReachesTarget) {
    const fs::path out = run_example("cube_mesh_walls");
    const auto row = last_row(out / "consolidate.csv");
    for (const char* axis : {"sxx", "syy", "szz"})
        EXPECT_NEAR(row.at(axis) / 1e5, 1.0, 0.01) << axis;
    EXPECT_LT(row.at("void_ratio"), 1.0);
    fs::remove_all(out);
}

}  // namespace
