// Issue 6, micromechanics of a shear stage end to end: a small drained triaxial test in the
// periodic cell writes the fabric eigenvalues and rose c_v in its time series, rose diagrams
// at its end and peak, the eight-layer representative-volume check in summary.json, and the
// work equations with the plastic dilatancy in <stage>_work.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/scenario_run.hpp"
#include "support/scenario_text.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Table = std::map<std::string, std::vector<std::string>>;

// 250 spheres compressed to 200 kPa by the cell's servo, then sheared drained to 3 % axial
// strain with M given (so the work equations use a known constant).
const std::string scenario = grainlab::testing::soft_sand_scenario_head() + R"(
[box]
min = [0, 0, 0]
max = ["9 mm", "9 mm", "9 mm"]
[sample.gas]
count = 250
radius_min = "0.5 mm"
radius_max = "0.7 mm"
[[stages]]
name = "consolidate"
steps = 16000
output_interval = 1000
[stages.cell]
x = { stress = "200 kPa" }
y = { stress = "200 kPa" }
z = { stress = "200 kPa" }
max_strain_rate = "50 /s"
[[stages]]
name = "shear"
protocol = "drained_triaxial"
steps = 40000
output_interval = 250
[stages.loading]
confining = "200 kPa"
axial_strain_rate = "2 /s"
[stages.stop]
axial_strain = 0.03
[stages.work_equations]
critical_state_ratio = 0.9
smoothing = 2
)";

// A CSV as columns of text cells by name.
Table read_table(const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
    Table columns;
    for (const auto& name : names) columns[name];
    while (std::getline(in, line)) {
        std::stringstream cells(line);
        std::string cell;
        for (const auto& name : names)
            if (std::getline(cells, cell, ',')) columns[name].push_back(cell);
    }
    return columns;
}

double at(const Table& t, const std::string& column, std::size_t row) {
    return std::stod(t.at(column).at(row));
}

class ShearMicromechanics : public grainlab::testing::ScenarioRunTest {
  protected:
    json run() { return run_scenario("out", scenario); }  // into dir_ / "out"
};

TEST_F(ShearMicromechanics, FabricRosesLayersAndWorkEquations) {
    const json summary = run();
    const json& shear = summary.at("stages").at(1);
    ASSERT_EQ(shear.at("name"), "shear");
    const json& results = shear.at("results");

    // Fabric eigenvalues: trace 1 (Phi normalised by N_c), largest - smallest = fabric_dev.
    const Table series = read_table(dir_ / "out/shear.csv");
    const std::size_t rows = series.at("step").size();
    ASSERT_GE(rows, 10u);
    for (std::size_t r = 0; r < rows; ++r) {
        const double f1 = at(series, "fabric_1", r), f2 = at(series, "fabric_2", r),
                     f3 = at(series, "fabric_3", r);
        EXPECT_NEAR(f1 + f2 + f3, 1.0, 1e-12) << "row " << r;
        EXPECT_GE(f1, f2);
        EXPECT_GE(f2, f3);
        EXPECT_NEAR(f1 - f3, at(series, "fabric_dev", r), 1e-12);
        const double s1 = at(series, "fabric_sliding_1", r), s3 = at(series, "fabric_sliding_3", r);
        const double sliding_sum = s1 + at(series, "fabric_sliding_2", r) + s3;
        if (at(series, "sliding_fraction", r) > 0.0) {
            EXPECT_NEAR(sliding_sum, 1.0, 1e-12);
        } else {
            EXPECT_EQ(sliding_sum, 0.0);
        }
        EXPECT_NEAR(s1 - s3, at(series, "fabric_dev_sliding", r), 1e-12);
        EXPECT_GE(at(series, "rose_cv", r), 0.0);
        EXPECT_GE(at(series, "rose_cv_dissipation", r), 0.0);
    }
    // Shearing along z makes the contacts anisotropic: the fabric deviator grows (measured in
    // six runs whose step differed by 1e-7 relative: from 0.021-0.035 to 0.039-0.054). The
    // rose's c_v cannot show it at 3 % strain: 18 bins of about 33 contacts each carry a
    // counting noise of about 1 / sqrt(33) = 0.17, its own size (it fell in two of the six).
    EXPECT_GT(at(series, "fabric_dev", rows - 1), at(series, "fabric_dev", 0));

    // Rose files: 3 planes x 18 bins; every contact in one bin per plane (none lies exactly
    // along a plane's normal), so each plane's counts sum to N_c = Z N_p / 2 at the end.
    const double particles = summary.at("particle_count").get<double>();
    const double end_contacts = at(series, "Z", rows - 1) * particles / 2.0;
    for (const char* when : {"end", "peak"}) {
        const Table rose = read_table(dir_ / "out/roses" / (std::string("shear_") + when + ".csv"));
        ASSERT_EQ(rose.at("plane").size(), 54u) << when;
        std::map<std::string, double> per_plane, dissipation;
        for (std::size_t r = 0; r < 54; ++r) {
            EXPECT_EQ(rose.at("plane")[r], (r < 18 ? "xy" : r < 36 ? "xz" : "yz"));
            EXPECT_EQ(at(rose, "bin", r), static_cast<double>(r % 18));
            EXPECT_EQ(at(rose, "angle_hi_deg", r) - at(rose, "angle_lo_deg", r), 10.0);
            const double n = at(rose, "contacts", r), sliding = at(rose, "sliding", r);
            per_plane[rose.at("plane")[r]] += n;
            EXPECT_GE(at(rose, "sliding_fraction", r), 0.0);
            EXPECT_LE(at(rose, "sliding_fraction", r), 1.0);
            EXPECT_LE(sliding, n);
            if (n > 0) {
                EXPECT_NEAR(at(rose, "sliding_fraction", r), sliding / n, 1e-15);
            }
            EXPECT_GE(at(rose, "friction_dissipation", r), 0.0);
            dissipation[rose.at("plane")[r]] += at(rose, "friction_dissipation", r);
        }
        // The present contacts' dissipation within the stage: some, and no more than the
        // stage's frictional dissipation (contacts that opened took theirs away).
        const double stage_friction = shear.at("ledger").at("E_friction").get<double>();
        for (const auto& [plane, sum] : dissipation) {
            EXPECT_GT(sum, 0.0) << when << " " << plane;
            EXPECT_LE(sum, stage_friction * (1.0 + 1e-12)) << when << " " << plane;
        }
        EXPECT_EQ(per_plane["xy"], per_plane["xz"]) << when;
        EXPECT_EQ(per_plane["xy"], per_plane["yz"]) << when;
        if (std::string(when) == "end") {
            EXPECT_NEAR(per_plane["xy"], end_contacts, 1e-6);
        }
    }
    // The peak is the observed row of the largest eta.
    double eta_max = 0.0;
    for (std::size_t r = 0; r < rows; ++r) eta_max = std::max(eta_max, at(series, "eta", r));
    EXPECT_DOUBLE_EQ(results.at("peak_roses").at("eta").get<double>(), eta_max);

    // Eight layers along z: their mean stress averages to the sample's contact stress.
    const json& layers = results.at("layers");
    ASSERT_EQ(layers.at("count"), 8);
    double p_sum = 0.0, e_min = 1e9, e_max = 0.0;
    for (const json& p : layers.at("p_Pa")) p_sum += p.get<double>();
    for (const json& e : layers.at("void_ratio")) {
        e_min = std::min(e_min, e.get<double>());
        e_max = std::max(e_max, e.get<double>());
    }
    const double p_sample = shear.at("p").get<double>();
    EXPECT_NEAR(p_sum / 8.0, p_sample, 1e-6 * p_sample);
    EXPECT_GT(e_min, 0.0);
    EXPECT_NEAR(layers.at("spread").at("void_ratio").get<double>(),
                (e_max - e_min) / (0.125 * [&] {
                    double s = 0.0;
                    for (const json& e : layers.at("void_ratio")) s += e.get<double>();
                    return s;
                }()),
                1e-12);

    // Work equations: M from the scenario; per increment, eq 24 is the Modified Cam Clay
    // increment times (M^2 + eta^2) / (2 M^2), so the two coincide where eta = M.
    const json& work = results.at("work_equations");
    EXPECT_EQ(work.at("M_source"), "scenario");
    EXPECT_EQ(work.at("M").get<double>(), 0.9);
    const Table w = read_table(dir_ / "out/shear_work.csv");
    for (const char* column :
         {"W_input", "W_plastic", "W_cam_clay", "W_cam_clay_total_shear", "W_modified_cam_clay",
          "W_free_energy", "W_dissipation", "W_thermodynamic", "E_friction", "dilatancy",
          "M_minus_eta", "dE_friction_d_eps_a", "D_plus_eta"})
        ASSERT_EQ(w.at(column).size(), rows) << column;
    EXPECT_EQ(at(w, "W_modified_cam_clay", 0), 0.0);
    const double M = 0.9;
    for (std::size_t r = 1; r < rows; ++r) {
        const double p = 0.5 * (at(w, "p", r) + at(w, "p", r - 1));
        const double q = 0.5 * (at(w, "q", r) + at(w, "q", r - 1));
        const double eta = q / p;
        const double d_mcc = at(w, "W_modified_cam_clay", r) - at(w, "W_modified_cam_clay", r - 1);
        const double d_phi = at(w, "W_dissipation", r) - at(w, "W_dissipation", r - 1);
        EXPECT_NEAR(d_phi, d_mcc * (M * M + eta * eta) / (2 * M * M), 1e-9 * std::abs(d_mcc) + 1e-18);
        // Eq 25: dW^p = dPsi2 + dPhi, accumulated.
        EXPECT_NEAR(at(w, "W_thermodynamic", r),
                    at(w, "W_free_energy", r) + at(w, "W_dissipation", r),
                    1e-9 * std::abs(at(w, "W_thermodynamic", r)) + 1e-15);
        EXPECT_NEAR(at(w, "M_minus_eta", r), M - eta, 1e-12);
    }
    // Shearing dissipates: the ledger's friction grows over the stage.
    EXPECT_GT(at(w, "E_friction", rows - 1), 0.0);
}

}  // namespace
