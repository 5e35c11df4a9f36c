// Strains in the stage CSV run from the stage's start: a drained triaxial test after an
// isotropic consolidation (which strains the cell by several per cent) starts at
// axial_strain = eps_v = eps_q = 0, as its work-equation series and its results do; the
// strains since the first stage are there under names that say so
// (axial_strain_cumulative, eps_v_cumulative) and continue across the stages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/scenario_run.hpp"
#include "support/series_csv.hpp"

namespace {

using grainlab::testing::SeriesCsv;

class StageStrains : public grainlab::testing::ScenarioRunTest {};

TEST_F(StageStrains, ShearAfterConsolidationStartsAtZero) {
    run_scenario("out", grainlab::testing::soft_sand_scenario_head() +
                            grainlab::testing::periodic_sand_gas("12 mm", 300) +
                            grainlab::testing::consolidation_stage(0.1, 100000) + R"(
[[stages]]
name = "shear"
protocol = "drained_triaxial"
steps = 20000
output_interval = 500
[stages.loading]
confining = "100 kPa"
axial_strain_rate = "4 /s"
[stages.stop]
axial_strain = 0.01
)");
    const SeriesCsv consolidation(dir_ / "out/consolidate.csv"), shear(dir_ / "out/shear.csv");
    // The consolidation strains the cell (a gas compressed to a packing).
    EXPECT_GT(consolidation.back("eps_v"), 0.1);
    EXPECT_EQ(consolidation.back("eps_v"), consolidation.back("eps_v_cumulative"));
    for (const char* column : {"axial_strain", "eps_x", "eps_y", "eps_z", "eps_v", "eps_q"})
        EXPECT_EQ(shear.front(column), 0.0) << column;
    EXPECT_EQ(shear.front("axial_strain_cumulative"),
              consolidation.back("axial_strain_cumulative"));
    EXPECT_EQ(shear.front("eps_v_cumulative"), consolidation.back("eps_v_cumulative"));
    // The stop criterion and the stage's own strain agree; the cumulative one is that plus
    // the consolidation's.
    EXPECT_GE(shear.back("axial_strain"), 0.01);
    EXPECT_LT(shear.back("axial_strain"), 0.012);  // checked on the rows: one interval over
    EXPECT_NEAR(shear.back("axial_strain_cumulative") - shear.front("axial_strain_cumulative"),
                shear.back("axial_strain"), 1e-15);
    // The work-equation series starts from the same reference.
    const SeriesCsv work(dir_ / "out/shear_work.csv");
    EXPECT_TRUE(work.has("axial_strain"));
    EXPECT_EQ(work.front("axial_strain"), 0.0);
    EXPECT_NEAR(work.back("axial_strain"), shear.back("axial_strain"), 1e-12);
}

}  // namespace
