// Paper 003's smoothing of boundary data ([output] boundary_smoothing, lab/boundary_smoothing.hpp):
// the mean of a wall's force over the steps k - W .. k + W. A disc resting on a floor with
// too large an overlap oscillates on its linear contact without loss; velocity Verlet turns a
// linear oscillator into an exact sampled sinusoid of phase step theta = 2 asin(omega dt / 2),
// so the mean of the floor's force over 2W + 1 steps is the weight plus the oscillation scaled
// by sin((2W + 1) theta / 2) / ((2W + 1) sin(theta / 2)) (the Dirichlet kernel), at every row
// whose window lies in the stage; the window is cut at the stage's ends, and a stage that is
// not run step by step (a consolidation) writes no smoothed series.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace {

using grainlab::testing::SeriesCsv;

class BoundarySmoothing : public grainlab::testing::ScenarioRunTest {};

TEST_F(BoundarySmoothing, TheMeanOfAnOscillationIsItsDirichletKernel) {
    const double r = 0.002, density = 1000.0, k_contact = 1e5, g = 9.81;
    const double mass = density * M_PI * r * r, weight = mass * g;
    const double rest = weight / k_contact;  // the overlap at rest
    // Placed at 1.5 times that overlap: it swings between 0.5 and 1.5 of it, never leaving.
    write("disc.csv",
          "x,y,z,r\n0," + std::to_string(r - 1.5 * rest) + ",0," + std::to_string(r) + "\n");
    const int half_width = 40;
    run_scenario("swing", R"([simulation]
dimension = 2
law = "linear"
gravity = [0, "-9.81 m/s2", 0]
time_step = "2e-5 s"
[[materials]]
name = "grain"
density = "1000 kg/m3"
normal_stiffness = "2e5 N/m"
shear_stiffness = "2e5 N/m"
friction = 0.5
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
material = "grain"
[sample]
csv = "disc.csv"
allow_overlap = true
[output]
boundary_smoothing = )" + std::to_string(half_width) +
                              R"(
[[stages]]
name = "swing"
steps = 600
output_interval = 50
)");
    const SeriesCsv instant(dir_ / "swing" / "swing.csv"),
        smoothed(dir_ / "swing" / "swing_smoothed.csv");
    ASSERT_EQ(smoothed.rows(), instant.rows());
    const double omega = std::sqrt(k_contact / mass), dt = 2e-5;
    const double theta = 2.0 * std::asin(0.5 * omega * dt);
    const double n = 2.0 * half_width + 1.0;
    const double kernel = std::sin(n * theta / 2.0) / (n * std::sin(theta / 2.0));
    ASSERT_LT(std::abs(kernel), 0.9);  // a window that visibly smooths
    int interior = 0;
    for (std::size_t k = 0; k < instant.rows(); ++k) {
        const double step = instant.at(k, "step");
        EXPECT_EQ(smoothed.at(k, "step"), step);
        EXPECT_EQ(smoothed.at(k, "time"), instant.at(k, "time"));
        if (step < half_width || step > 600 - half_width) {
            EXPECT_LT(smoothed.at(k, "steps_averaged"), n);  // cut at the stage's ends
            continue;
        }
        EXPECT_EQ(smoothed.at(k, "steps_averaged"), n);
        const double swing = instant.at(k, "wall_floor_fy") - weight;
        EXPECT_NEAR(smoothed.at(k, "wall_floor_fy") - weight, kernel * swing, 1e-9 * weight) << k;
        EXPECT_NEAR(smoothed.at(k, "wall_floor_fx"), 0.0, 1e-12 * weight);
        ++interior;
    }
    EXPECT_GE(interior, 10);
}

}  // namespace
