// Issue 5, the protocols' results end to end: probes and an oedometer in the periodic cell
// report G > 0, kappa > 0 and K0 in (0, 1) with Jaky's angle; a cylinder with platens and
// a radial servo wall (paper 001) consolidates and runs a drained test holding the mean
// radial stress within 1% on average.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/scenario_run.hpp"
#include "support/scenario_text.hpp"
#include "support/series_csv.hpp"

namespace {

using json = nlohmann::json;

// Loaded by the cylinder's servo walls.
const std::string consolidate = grainlab::testing::consolidation_stage(
    0.1, 200000, grainlab::testing::Loader::servo_walls);

class ProtocolResults : public grainlab::testing::ScenarioRunTest {
  protected:
    json run(const std::string& name, const std::string& scenario) {
        return run_scenario(name, scenario);
    }
};

TEST_F(ProtocolResults, ProbesAndOedometerInThePeriodicCell) {
    const json s = run("cell", grainlab::testing::soft_sand_scenario_head() +
                                   grainlab::testing::periodic_sand_gas("14 mm", 500) +
                                   grainlab::testing::consolidation_stage(0.1) + R"(

[[stages]]
name = "shear_probe"
protocol = "shear_probe"
steps = 20000
output_interval = 10
[stages.loading]
axial_strain_rate = "1 /s"
amplitude = 2e-4

[[stages]]
name = "isotropic_probe"
protocol = "isotropic_probe"
steps = 100000
output_interval = 500
[stages.loading]
amplitude = 0.05

[[stages]]
name = "oedometer"
protocol = "oedometer"
steps = 100000
output_interval = 500
[stages.loading]
axial_strain_rate = "2 /s"
[stages.stop]
axial_strain = 0.02
)");
    const json& stages = s.at("stages");
    ASSERT_EQ(stages.size(), 4u);
    EXPECT_GT(stages[1].at("results").at("G_Pa").get<double>(), 1e6);
    EXPECT_GT(stages[2].at("results").at("kappa").get<double>(), 0.0);
    const double k0 = stages[3].at("results").at("K0").get<double>();
    EXPECT_GT(k0, 0.1);
    EXPECT_LT(k0, 1.0);
    EXPECT_GT(stages[3].at("results").at("phi_K0_deg").get<double>(), 0.0);
}

TEST_F(ProtocolResults, CylinderWithARadialServoRunsADrainedTest) {
    const std::string servo = "{ stress = \"100 kPa\", max_speed = \"0.2 m/s\" }";
    const json s = run("cylinder", grainlab::testing::soft_sand_scenario_head() +
                                       grainlab::testing::platens_in_cylinder("16 mm", "8 mm", servo, servo) +
                                       R"(
[sample.gas]
count = 500
grading = { d50 = "1.2 mm", cu = 1.5 }
region_min = ["-8 mm", "-8 mm", "0 mm"]
region_max = ["8 mm", "8 mm", "16 mm"]
)" + consolidate + R"(
[[stages]]
name = "shear"
protocol = "drained_triaxial"
steps = 400000
output_interval = 500
[stages.loading]
confining = "100 kPa"
axial_strain_rate = "1 /s"
[stages.stop]
axial_strain = 0.02
)");
    // The mean radial stress (sxx + syy)/2 over the test's rows after its first (the
    // stage's start, before the axial drive).
    const grainlab::testing::SeriesCsv csv(dir_ / "cylinder/shear.csv");
    double sum = 0.0;
    const int rows = static_cast<int>(csv.rows()) - 1;
    for (std::size_t k = 1; k < csv.rows(); ++k) sum += 0.5 * (csv.at(k, "sxx") + csv.at(k, "syy"));
    ASSERT_GT(rows, 5);
    EXPECT_NEAR(sum / rows / 1e5, 1.0, 0.01);
    EXPECT_GT(s.at("stages").at(1).at("q").get<double>(), 0.2e5);
}

}  // namespace
