// Radius growth to a target ([stages.grow] pressure or porosity, lab/growth_stage.hpp), as
// paper 001 prepares its cylinder: a random gas of 220 spheres (0.9-1 mm at full size,
// placed at 0.7 of it) in a cylinder of diameter 12 mm with a fixed bottom platen and a
// servo top platen at 100 kPa, the linear law of paper 001's Table 1, local damping 0.7 and
// the preparation friction 0.05.
//  - To 100 kPa: the Love-Weber mean stress ends within the stage's tolerance (1 %) in
//    equilibrium (99.85 kPa measured); the stored energy never exceeds twice its final value
//    on the way (1.19 times measured: the servo brings the stress up from below, it does not
//    overshoot and release); with contact_onset = "balanced" the stage's balance error is
//    below 1e-6 of its largest ledger change (W_growth): 2.9e-8 at 0.2 x the time-step
//    estimate and 1.2e-8 at 0.1, measured. With the law's force at onset it is the
//    integrator's error where the gas's contacts open and close in mid-step: 1.07e-4 and
//    2.6e-5, second order (asserted to fall by more than 2.5 when the step is halved; first
//    order gives 2), as in a consolidation from a gas (docs/theory/energy-ledger.md); it is
//    not the growth's booking, which growth_servo_test.cpp checks on closed contacts.
//  - To a porosity, in fixed walls: reached within 0.005 (the last step lands on it: 0.44000000
//    measured, at 1.5 MPa: denser than the packing jams at, the grains are pressed together).
//  - The growth factor reported is the radii's common ratio to their size at the start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace grainlab {
namespace {

const std::string platen_servo = "{ stress = \"100 kPa\", max_speed = \"0.05 m/s\" }";

std::string cylinder_gas(const std::string& growth, double safety = 0.2,
                         const std::string& top_servo = platen_servo,
                         const std::string& onset = "balanced") {
    return R"([simulation]
law = "linear"
seed = 3
contact_onset = ")" + onset + R"("
time_step_safety = )" + std::to_string(safety) + R"(

[damping]
local = 0.7

[[materials]]
name = "grain"
density = "2650 kg/m3"
normal_stiffness = "3e6 N/m"
shear_stiffness = "3e6 N/m"
friction = 0.8

[[materials]]
name = "wall"
density = "2650 kg/m3"
normal_stiffness = "3e5 N/m"
shear_stiffness = "3e5 N/m"
friction = 0.0

)" + testing::platens_in_cylinder("12 mm", "6 mm", top_servo, "") + R"(
[sample.gas]
count = 220
grading = { diameter_min = "1.8 mm", diameter_max = "2.0 mm" }
radius_factor = 0.7
region_min = ["-6 mm", "-6 mm", "0 mm"]
region_max = ["6 mm", "6 mm", "12 mm"]

[[stages]]
name = "expand"
steps = 400000
output_interval = 1000
[stages.grow]
rate = "50 /s"
friction = 0.05
)" + growth;
}

double stage_balance(const nlohmann::json& summary) {
    return summary["stages"][0]["energy_error_rel"].get<double>();
}

class GrowthTarget : public testing::ScenarioRunTest {};

TEST_F(GrowthTarget, GasGrowsToTheMeanStressWithoutOvershoot) {
    const auto summary = run_scenario("stress", cylinder_gas("pressure = \"100 kPa\"\n"));
    const auto& stage = summary["stages"][0];
    const auto& growth = stage["results"]["growth"];
    EXPECT_EQ(growth["target"], "pressure");
    EXPECT_NEAR(growth["mean_stress"].get<double>(), 1e5, 1e3);  // stress_tolerance 0.01
    EXPECT_NEAR(stage["p"].get<double>(), growth["mean_stress"].get<double>(), 1e-9 * 1e5);
    EXPECT_LE(growth["equilibrium"]["unbalanced_force_ratio"].get<double>(), 0.01);
    EXPECT_LE(growth["equilibrium"]["kinetic_ratio"].get<double>(), 1e-3);
    EXPECT_EQ(growth["friction_prep"], 0.05);
    // The gas was placed at 0.7 of full size; at 100 kPa the radii are near full size.
    const double factor = growth["factor"].get<double>();
    EXPECT_GT(factor, 1.3);
    EXPECT_LT(factor, 1.5);
    // Every radius grew by that factor: its full-size diameter is within the grading.
    std::ifstream sample(dir_ / "stress" / "sample-expand.csv");
    std::string line;
    std::getline(sample, line);  // x,y,z,r,...
    double smallest = 1.0, largest_d = 0.0;
    while (std::getline(sample, line)) {
        std::stringstream cells(line);
        std::string cell;
        for (int k = 0; k < 4; ++k) std::getline(cells, cell, ',');
        const double full_size_diameter = 2.0 * std::stod(cell) / (0.7 * factor);
        smallest = std::min(smallest, full_size_diameter);
        largest_d = std::max(largest_d, full_size_diameter);
    }
    EXPECT_GE(smallest, 1.8e-3 * (1.0 - 1e-9));
    EXPECT_LE(largest_d, 2.0e-3 * (1.0 + 1e-9));
    EXPECT_LT(smallest, 1.82e-3);  // the grading's range, not one size
    EXPECT_GT(largest_d, 1.98e-3);

    const testing::SeriesCsv series(dir_ / "stress" / "expand.csv");
    const double final_strain = series.back("E_strain_n") + series.back("E_strain_t");
    double largest = 0.0;
    for (std::size_t r = 0; r < series.rows(); ++r)
        largest = std::max(largest, series.at(r, "E_strain_n") + series.at(r, "E_strain_t"));
    std::printf("[ growth ] to 100 kPa: p = %.6g Pa, factor %.5f, largest / final stored energy "
                "%.3f, stage balance %.3g\n",
                growth["mean_stress"].get<double>(), factor, largest / final_strain,
                stage_balance(summary));
    EXPECT_LE(largest, 2.0 * final_strain) << "largest " << largest << " J, final " << final_strain;
    EXPECT_GT(final_strain, 0.0);
    EXPECT_LT(std::abs(stage_balance(summary)), 1e-6);
}

TEST_F(GrowthTarget, BalanceErrorWithTheLawsForceAtOnsetIsSecondOrder) {
    const std::string target = "pressure = \"100 kPa\"\n";
    const double coarse =
        stage_balance(run_scenario("coarse", cylinder_gas(target, 0.2, platen_servo, "law")));
    const double fine =
        stage_balance(run_scenario("fine", cylinder_gas(target, 0.1, platen_servo, "law")));
    const double balanced = stage_balance(run_scenario("balanced", cylinder_gas(target, 0.1)));
    std::printf("[ growth ] stage balance with the law's force at onset %.3g at 0.2 x the "
                "estimate, %.3g at 0.1 x; balanced %.3g at 0.1 x\n", coarse, fine, balanced);
    EXPECT_LT(std::abs(coarse), 2.5e-4);
    EXPECT_GT(std::abs(coarse), 2.5 * std::abs(fine)) << coarse << " then " << fine;
    EXPECT_LT(std::abs(balanced), 1e-6);
}

TEST_F(GrowthTarget, GasGrowsToThePorosityInFixedWalls) {
    const auto summary = run_scenario("porosity", cylinder_gas("porosity = 0.44\n", 0.2, ""));
    const auto& stage = summary["stages"][0];
    const auto& growth = stage["results"]["growth"];
    EXPECT_EQ(growth["target"], "porosity");
    std::printf("[ growth ] to porosity 0.44: %.8f, p = %.6g Pa\n", growth["porosity"].get<double>(),
                growth["mean_stress"].get<double>());
    EXPECT_NEAR(growth["porosity"].get<double>(), 0.44, 0.005);
    EXPECT_NEAR(stage["porosity"].get<double>(), growth["porosity"].get<double>(), 1e-12);
    EXPECT_NEAR(growth["void_ratio"].get<double>(), 0.44 / 0.56, 0.005 / 0.56 / 0.56 * 1.1);
    EXPECT_LE(growth["equilibrium"]["unbalanced_force_ratio"].get<double>(), 0.01);
}

}  // namespace
}  // namespace grainlab
