// A tiny drained shear in the deforming periodic cell, end to end: the time-series columns
// after the ledger (work split, inertia number, deviatoric fabric) hold sane values row by
// row, the cell's work split adds up to W_boundary, and the stage's results in summary.json
// carry the macro parameters of a shearing stage.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// As examples/periodic_triaxial.toml, with 120 spheres and short stages: compressed to
// 500 kPa by the cell's servo, then z shortened at a constant rate, x and y held at 500 kPa.
const char* tiny_periodic_shear = R"(
[simulation]
law = "hertz_mindlin"
seed = 3
[damping]
local = 0.3
[[materials]]
name = "sand"
density = "2670 kg/m3"
shear_modulus = "1 GPa"
poisson_ratio = 0.2
friction = 0.3
[box]
min = [0, 0, 0]
max = ["7 mm", "7 mm", "7 mm"]
[sample.gas]
count = 120
radius_min = "0.5 mm"
radius_max = "0.7 mm"
[[stages]]
name = "consolidate"
steps = 16000
output_interval = 1000
[stages.cell]
x = { stress = "500 kPa" }
y = { stress = "500 kPa" }
z = { stress = "500 kPa" }
max_strain_rate = "50 /s"
[[stages]]
name = "shear"
steps = 8000
output_interval = 250
[stages.cell]
x = { stress = "500 kPa" }
y = { stress = "500 kPa" }
z = { strain_rate = "2 /s" }
)";

// A CSV time series as columns by name.
std::map<std::string, std::vector<double>> read_series(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
    std::map<std::string, std::vector<double>> columns;
    while (std::getline(in, line)) {
        std::stringstream cells(line);
        std::string cell;
        for (const auto& name : names)
            if (std::getline(cells, cell, ',')) columns[name].push_back(std::stod(cell));
    }
    return columns;
}

class PeriodicShearResults : public grainlab::testing::ScratchDirTest {};

TEST_F(PeriodicShearResults, NewColumnsAndResultsAreSane) {
    write("shear.toml", tiny_periodic_shear);
    const std::string command = "cd \"" + dir_.string() +
                                "\" && \"" GRAINLAB_BINARY
                                "\" run shear.toml --no-report -o out 2>out.log";
    const int raw = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << slurp(dir_ / "out.log");

    auto series = read_series(dir_ / "out/shear.csv");
    for (const char* name : {"W_distortional", "W_volumetric", "inertia_number", "fabric_dev",
                             "fabric_dev_sliding", "Z", "Zm", "sliding_fraction", "W_boundary"})
        ASSERT_TRUE(series.count(name)) << name;
    EXPECT_FALSE(series.count("K0"));  // not an oedometer stage
    const std::size_t rows = series["step"].size();
    ASSERT_EQ(rows, 1u + 8000u / 250u);
    for (std::size_t k = 0; k < rows; ++k) {
        SCOPED_TRACE("row " + std::to_string(k));
        EXPECT_GE(series["fabric_dev"][k], 0.0);
        EXPECT_LE(series["fabric_dev"][k], 1.0);
        EXPECT_GE(series["fabric_dev_sliding"][k], 0.0);
        EXPECT_LE(series["fabric_dev_sliding"][k], 1.0);
        EXPECT_GE(series["sliding_fraction"][k], 0.0);
        EXPECT_LE(series["sliding_fraction"][k], 1.0);
        EXPECT_GE(series["Zm"][k], series["Z"][k]);
        // The first row has no strain rate yet; the shear then deforms the cell.
        if (k > 0) {
            EXPECT_GT(series["inertia_number"][k], 0.0);
        }
        // The cell is the only boundary: its split is the whole of W_boundary (eqs 6-7).
        const double w = series["W_boundary"][k];
        EXPECT_NEAR(series["W_distortional"][k] + series["W_volumetric"][k], w, 1e-6 * std::abs(w));
    }
    EXPECT_GT(series["W_distortional"].back(), 0.0);  // shearing does distortional work
    EXPECT_GT(series["fabric_dev"].back(), 0.0);      // and makes the fabric anisotropic

    const json summary = json::parse(slurp(dir_ / "out/summary.json"));
    const json& shear = summary.at("stages").at(1);
    ASSERT_EQ(shear.at("name"), "shear");
    const json& r = shear.at("results");
    for (const char* key : {"void_ratio_initial", "void_ratio_final", "E50_Pa", "nu50", "q_peak_Pa",
                            "axial_strain_at_peak", "phi_peak_deg", "psi_dilatancy_deg", "energy"})
        EXPECT_TRUE(r.contains(key)) << key;
    EXPECT_GT(r.at("E50_Pa").get<double>(), 0.0);
    EXPECT_GT(r.at("q_peak_Pa").get<double>(), 0.0);
    const double phi = r.at("phi_peak_deg").get<double>();
    EXPECT_GT(phi, 0.0);
    EXPECT_LT(phi, 90.0);
    EXPECT_EQ(r.at("void_ratio_final").get<double>(), series["void_ratio"].back());
    EXPECT_EQ(r.at("energy").at("W_boundary_stage").get<double>(),
              series["W_boundary"].back() - series["W_boundary"].front());
    EXPECT_LT(std::abs(r.at("energy").at("energy_error_rel").get<double>()), 0.05);
    // The consolidating stage does not shear: no triaxial parameters there.
    const json& consolidate = summary.at("stages").at(0).at("results");
    EXPECT_TRUE(consolidate.contains("void_ratio_final"));
    EXPECT_FALSE(consolidate.contains("E50_Pa"));
}

}  // namespace
