// The laboratory protocols in the plane (issue 21; docs/theory/two-dimensions.md, "Laboratory
// tests in the plane"): the axial direction is y, the lateral one x.
//
// Closed forms: a triangular lattice of equal discs (spacing d, contact stiffnesses kn, kt) is
// an isotropic elastic solid in the plane with, under an affine strain (every disc is a centre
// of symmetry, so no disc turns and no torque arises),
//     lambda = sqrt(3)/4 (kn - kt),   mu = sqrt(3)/4 (kn + kt)           (per unit thickness)
// (the strain energy of the three bond directions per disc, (1/A) sum 1/2 (kn dn^2 + kt dt^2),
// A = sqrt(3)/2 d^2, averaged with <n n n n> = (dd + dd + dd)/8). Hence
//     oedometer (eps_x = 0)          K0 = d sxx / d syy = lambda / (lambda + 2 mu)
//                                      = (kn - kt) / (3 kn + kt)
//     drained (sxx held)             E = 4 mu (lambda + mu) / (lambda + 2 mu), nu = K0
//     undrained, shear probe         dq / d eps_a = 4 mu, G = mu, p' held
// A prestress of overlap 1e-4 d keeps every bond closed; its geometric terms and the natural
// strains of the finite increments leave 0.3 % at most in K0 and 0.1 % in E, nu, G (measured),
// against the tolerances below.
//
// With walls: 400 random discs consolidated by servo walls and sheared by the lid while the
// right wall holds the confining stress: the stress held, the results read from the plane's
// invariants (sin phi = (R - 1) / (R + 1), R = syy / sxx, paper 003 eq 6.5), the ledger closed,
// and the files alike on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/planar_mold.hpp"
#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace {

using json = nlohmann::json;
using grainlab::testing::SeriesCsv;

// Contact stiffnesses: the materials' 1e5 and 5e4 N/m in series.
constexpr double kn = 5e4, kt = 2.5e4;
const double lambda = std::sqrt(3.0) / 4.0 * (kn - kt);
const double mu = std::sqrt(3.0) / 4.0 * (kn + kt);

constexpr double radius = 1e-3;
constexpr int columns = 10, rows = 10;  // rows even: the cell tiles the lattice
constexpr double spacing = 2.0 * radius * (1.0 - 1e-4);
const double row_height = spacing * std::sqrt(3.0) / 2.0;
// The prestress of the overlap: three bonds of force kn (2r - d) per disc of area A.
const double prestress = std::sqrt(3.0) * kn * (2.0 * radius - spacing) / spacing;

std::string lattice_csv() {
    std::ostringstream csv;
    csv << "x,y,z,r\n" << std::setprecision(17);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i)
            csv << (i + 0.5 * (j % 2) + 0.25) * spacing << ',' << (j + 0.5) * row_height << ",0,"
                << radius << '\n';
    return csv.str();
}

std::string lattice_scenario(const std::string& protocol, const std::string& loading,
                             long long steps) {
    std::ostringstream s;
    s << std::setprecision(17) << R"(
[simulation]
dimension = 2
law = "linear"
[damping]
local = 0.2
[[materials]]
name = "grain"
density = "1000 kg/m3"
normal_stiffness = "1e5 N/m"
shear_stiffness = "5e4 N/m"
friction = 1.0
[box]
min = [0, 0, "-1 mm"]
max = [)"
      << columns * spacing << ", " << rows * row_height << R"(, "1 mm"]
periodic = [true, true, false]
[sample]
csv = "lattice.csv"
allow_overlap = true
[[stages]]
name = "test"
output_interval = 1000
steps = )"
      << steps << "\nprotocol = \"" << protocol << "\"\n[stages.loading]\n"
      << loading << "\n";
    return s.str();
}

class Biaxial : public grainlab::testing::ScenarioRunTest {
  protected:
    void SetUp() override {
        ScenarioRunTest::SetUp();
        write("lattice.csv", lattice_csv());
    }
    static json results(const json& summary) { return summary.at("stages").at(0).at("results"); }
};

TEST_F(Biaxial, OedometerOfATriangularLatticeGivesTheClosedFormK0) {
    const json summary = run_scenario(
        "oedometer", lattice_scenario("oedometer", "axial_strain_rate = \"0.001 /s\"", 20000));
    const SeriesCsv csv(dir_ / "oedometer" / "test.csv");
    ASSERT_NEAR(csv.front("sxx"), prestress, 1e-6 * prestress);
    EXPECT_NEAR(csv.back("axial_strain"), 1e-3, 1e-5);
    EXPECT_EQ(csv.back("eps_x"), 0.0);
    EXPECT_EQ(csv.back("axial_strain"), csv.back("eps_y"));  // y is the axial direction
    const double d_sxx = csv.back("sxx") - csv.front("sxx");
    const double d_syy = csv.back("syy") - csv.front("syy");
    EXPECT_NEAR(d_sxx / d_syy / (lambda / (lambda + 2.0 * mu)), 1.0, 0.01);
    EXPECT_NEAR(d_syy / csv.back("axial_strain") / (lambda + 2.0 * mu), 1.0, 0.005);
    // The K0 column and the stage's K0 are sxx / syy, prestress included.
    EXPECT_NEAR(csv.back("K0"), csv.back("sxx") / csv.back("syy"), 1e-12);
    const json r = results(summary);
    EXPECT_GT(r.at("K0").get<double>(), csv.back("K0"));  // falls from 1 as syy grows
    EXPECT_LT(r.at("K0").get<double>(), 1.0);
    EXPECT_LT(std::abs(r.at("energy").at("energy_error_rel").get<double>()), 1e-6);
}

TEST_F(Biaxial, DrainedTestOfATriangularLatticeGivesItsYoungModulusAndPoissonRatio) {
    const std::string loading =
        "axial_strain_rate = \"0.0002 /s\"\nconfining = \"" + std::to_string(prestress) + " Pa\"";
    const json summary =
        run_scenario("drained", lattice_scenario("drained_triaxial", loading, 20000));
    const json r = results(summary);
    const double young = 4.0 * mu * (lambda + mu) / (lambda + 2.0 * mu);
    EXPECT_NEAR(r.at("E50_Pa").get<double>() / young, 1.0, 0.005);
    EXPECT_NEAR(r.at("nu50").get<double>() / (lambda / (lambda + 2.0 * mu)), 1.0, 0.005);
    // The lattice has no peak: the results say so rather than pass E50 off as a test's.
    EXPECT_EQ(r.at("validity").at("nu50").get<std::string>().rfind("not valid: no peak", 0), 0u);
    const SeriesCsv csv(dir_ / "drained" / "test.csv");
    for (std::size_t k = 0; k < csv.rows(); ++k)
        EXPECT_NEAR(csv.at(k, "sxx") / prestress, 1.0, 1e-3) << k;  // the confining held
    // The plane's q and p' (two-dimensions.md): q = syy - sxx with sxy ~ 0.
    EXPECT_NEAR(r.at("q_peak_Pa").get<double>(), csv.back("syy") - csv.back("sxx"),
                1e-6 * csv.back("q"));
    const double ratio = csv.back("syy") / csv.back("sxx");
    EXPECT_NEAR(r.at("phi_peak_deg").get<double>(),
                std::asin((ratio - 1.0) / (ratio + 1.0)) * 180.0 / M_PI, 1e-9);
    EXPECT_LT(std::abs(r.at("energy").at("energy_error_rel").get<double>()), 1e-6);
}

TEST_F(Biaxial, ConstantAreaTestsOfATriangularLatticeGiveItsShearModulus) {
    const json probe = run_scenario(
        "probe", lattice_scenario("shear_probe",
                                  "amplitude = 5e-5\naxial_strain_rate = \"0.001 /s\"", 20000));
    EXPECT_NEAR(results(probe).at("G_Pa").get<double>() / mu, 1.0, 0.005);

    const json undrained = run_scenario(
        "undrained",
        lattice_scenario("undrained_triaxial", "axial_strain_rate = \"0.0002 /s\"", 5000));
    const json r = results(undrained);
    EXPECT_LT(std::abs(r.at("volume_change_rel").get<double>()), 1e-9);
    const double q = r.at("q_peak_Pa").get<double>();
    EXPECT_NEAR(q / r.at("axial_strain").get<double>() / (4.0 * mu), 1.0, 0.005);
    // A drained path from the same start holds sxx: p = p0 + q/2 in the plane, while the
    // undrained one keeps p0 (lambda + mu times eps_v = 0).
    EXPECT_NEAR(r.at("excess_pore_pressure_Pa").get<double>() / (0.5 * q), 1.0, 0.005);
}

// 400 discs between a floor, a left wall, a servo right wall and a servo lid, consolidated
// to 1 kPa, then sheared by the lid at 0.05 /s (the lid at about 5 mm/s, paper 003's 10 mm/s
// on a sample twice as tall) while the right wall holds 1 kPa.
const std::string walled =
    grainlab::testing::planar_mold("120 mm", "1 kPa", false) + R"([sample.gas]
count = 400
radius_min = "1.5 mm"
radius_max = "2 mm"
region_min = [0, 0, "-1 mm"]
region_max = ["80 mm", "120 mm", "1 mm"]
[[stages]]
name = "consolidate"
steps = 300000
output_interval = 1000
[stages.consolidate]
pressure = "1 kPa"
[[stages]]
name = "biaxial"
steps = 200000
output_interval = 1000
protocol = "drained_triaxial"
[stages.loading]
confining = "1 kPa"
axial_strain_rate = "0.05 /s"
[stages.stop]
axial_strain = 0.15
)";

TEST_F(Biaxial, ServoWallsHoldTheConfiningStressWhileTheLidShearsTheDiscs) {
    const json summary = run_scenario("walls", walled);
    write("walls2.toml", walled);
    ASSERT_EQ(grainlab::testing::run_grainlab(
                  dir_, "run --no-report walls2.toml -o walls2 --threads 2", "walls2.log"),
              0);
    for (const char* file : {"consolidate.csv", "biaxial.csv", "sample-biaxial.csv"})
        EXPECT_TRUE(slurp(dir_ / "walls" / file) == slurp(dir_ / "walls2" / file)) << file;

    const SeriesCsv csv(dir_ / "walls" / "biaxial.csv");
    const json r = summary.at("stages").at(1).at("results");
    EXPECT_EQ(r.at("stopped_by"), "axial_strain");
    // The right wall's servo holds 1 kPa on the wall (force over its length times 1 m) and
    // the sample's sxx with it. The servo's speed is proportional to its force error, so the
    // wall lags the sample's dilation by about 1 % at this rate (2.6 % at 0.1 /s); row to
    // row on 400 discs up to 2.3 % on the wall and 5.0 % in sxx (measured).
    double wall = 0.0, sxx = 0.0;
    for (std::size_t k = 1; k < csv.rows(); ++k) {
        EXPECT_NEAR(csv.at(k, "wall_right_stress") / 1e3, 1.0, 0.04) << k;
        EXPECT_NEAR(csv.at(k, "sxx") / 1e3, 1.0, 0.06) << k;
        wall += csv.at(k, "wall_right_stress") / (csv.rows() - 1);
        sxx += csv.at(k, "sxx") / (csv.rows() - 1);
    }
    EXPECT_NEAR(wall / 1e3, 1.0, 0.015);
    EXPECT_NEAR(sxx / 1e3, 1.0, 0.025);
    EXPECT_EQ(csv.back("axial_strain"), csv.back("eps_y"));
    EXPECT_EQ(csv.back("eps_z"), 0.0);
    // The lid came down by the axial strain: H = H0 exp(-eps_a).
    EXPECT_NEAR(csv.back("wall_lid_position") / csv.front("wall_lid_position"),
                std::exp(-csv.back("axial_strain")), 1e-9);
    // The peak from the plane's stresses (paper 003, eq 6.5) and q = syy - sxx.
    double ratio = 0.0;
    for (std::size_t k = 0; k < csv.rows(); ++k)
        ratio = std::max(ratio, csv.at(k, "syy") / csv.at(k, "sxx"));
    EXPECT_NEAR(r.at("phi_peak_deg").get<double>(),
                std::asin((ratio - 1.0) / (ratio + 1.0)) * 180.0 / M_PI, 1e-9);
    EXPECT_GT(r.at("phi_peak_deg").get<double>(), 10.0);  // a frictional sample's strength
    EXPECT_LT(r.at("phi_peak_deg").get<double>(), 35.0);
    ASSERT_TRUE(r.contains("psi_dilatancy_deg"));
    ASSERT_TRUE(r.contains("E50_Pa"));
    // The plane's rose diagrams at the end and the peak, of the x-y plane alone; the series'
    // rose_cv is the c_v of the same 18 bins; no 3D layers or work equations (two-dimensions.md).
    EXPECT_FALSE(std::filesystem::exists(dir_ / "walls" / "biaxial_work.csv"));
    EXPECT_FALSE(r.contains("layers"));
    ASSERT_TRUE(r.contains("peak_roses"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "walls" / "roses" / "biaxial_peak.csv"));
    const SeriesCsv rose(dir_ / "walls" / "roses" / "biaxial_end.csv");
    ASSERT_EQ(rose.rows(), 18u);
    double sum = 0.0, sum_squares = 0.0;
    for (std::size_t k = 0; k < rose.rows(); ++k) {
        EXPECT_TRUE(std::isnan(rose.at(k, "plane")));  // the text "xy"
        sum += rose.at(k, "contacts");
        sum_squares += rose.at(k, "contacts") * rose.at(k, "contacts");
    }
    EXPECT_GT(sum, 300.0);  // 400 discs at Z near 3 (walls' contacts not among them)
    const double mean = sum / 18.0;
    EXPECT_NEAR(csv.back("rose_cv"), std::sqrt(sum_squares / 18.0 - mean * mean) / mean, 1e-12);
    EXPECT_EQ(slurp(dir_ / "walls" / "roses" / "biaxial_end.csv").find("\nxz,"), std::string::npos);
    EXPECT_GT(csv.back("fabric_1"), csv.back("fabric_2"));  // sheared: anisotropic
    EXPECT_NEAR(csv.back("fabric_3"), 0.0, 1e-15);  // the eigenvalue solver's round-off
    EXPECT_NEAR(csv.back("fabric_dev"), csv.back("fabric_1") - csv.back("fabric_2"), 1e-15);
    // The ledger closes as in 3D: 3.0e-5 of the stage's largest change (the collisions'
    // onset error of the law's force, energy-ledger.md).
    EXPECT_LT(std::abs(r.at("energy").at("energy_error_rel").get<double>()), 1e-4);
}

}  // namespace
