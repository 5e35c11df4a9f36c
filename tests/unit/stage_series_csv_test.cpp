// The stage CSV writer: the optional columns in their contract order, and the values it
// derives per row (the inertia number from the strain rate since the previous row, K0).
#include "grainlab/io/stage_series_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"

namespace grainlab::io {
namespace {

class StageSeriesCsvTest : public grainlab::testing::ScratchDirTest {
  protected:
    std::vector<std::vector<std::string>> table(const std::filesystem::path& csv) {
        std::vector<std::vector<std::string>> rows;
        std::ifstream in(csv);
        for (std::string line; std::getline(in, line);) {
            std::vector<std::string> cells;
            std::stringstream s(line);
            for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
            rows.push_back(cells);
        }
        return rows;
    }
};

SeriesLayout full_layout() {
    SeriesLayout layout;
    layout.stress = layout.work_split = layout.earth_pressure = true;
    layout.d50 = 1e-3;
    layout.particle_density = 2500.0;
    return layout;
}

TEST_F(StageSeriesCsvTest, OptionalColumnsFollowTheLedgerInContractOrder) {
    const auto all = StageSeriesCsv::columns(full_layout());
    const std::vector<std::string> tail(all.end() - 20, all.end());
    EXPECT_EQ(tail, (std::vector<std::string>{"energy_error", "W_distortional", "W_volumetric",
                                              "inertia_number", "fabric_dev", "fabric_dev_sliding",
                                              "K0", "fabric_1", "fabric_2", "fabric_3",
                                              "fabric_sliding_1", "fabric_sliding_2",
                                              "fabric_sliding_3", "rose_cv",
                                              "rose_cv_dissipation", "gamma_xy",
                                              "gamma_xz", "gamma_yz",
                                              "axial_strain_cumulative",
                                              "eps_v_cumulative"}));
    const auto bare = StageSeriesCsv::columns(SeriesLayout{});
    // step,time; Z,Zm,sliding; the ledger; fabric_dev(_sliding); eigenvalues; rose c_v
    EXPECT_EQ(bare.size(), 2u + 3u + 14u + 2u + 6u + 2u);
    EXPECT_EQ(bare.back(), "rose_cv_dissipation");
}

TEST_F(StageSeriesCsvTest, InertiaNumberFromTheRateSinceThePreviousRowAndK0) {
    const auto path = dir_ / "stage.csv";
    StageSeriesCsv series(path, full_layout());
    SeriesRow row;
    row.observation.has_stress = true;
    row.observation.stress = {4e4, 0, 0, 0, 6e4, 0, 0, 0, 1e5};  // p' = 66.67 kPa, K0 = 0.5
    row.fabric_dev = 0.25;
    series.write_row(row);
    row.time = 1e-3;
    row.step = 10;
    row.observation.strain.normal.z = 1e-3;  // 1 /s
    series.write_row(row);
    series.commit();
    const auto rows = table(path);
    ASSERT_EQ(rows.size(), 3u);
    const auto& names = rows[0];
    auto value = [&](std::size_t r, const std::string& name) {
        const auto at = std::find(names.begin(), names.end(), name) - names.begin();
        return std::stod(rows[r].at(static_cast<std::size_t>(at)));
    };
    EXPECT_EQ(value(1, "inertia_number"), 0.0);  // no previous row
    const double expected = 1.0 * 1e-3 * std::sqrt(2500.0 / (2e5 / 3.0));
    EXPECT_NEAR(value(2, "inertia_number"), expected, 1e-12 * expected);
    EXPECT_NEAR(series.peak_inertia_number(), expected, 1e-12 * expected);
    EXPECT_DOUBLE_EQ(value(2, "K0"), 0.5);
    EXPECT_DOUBLE_EQ(value(2, "fabric_dev"), 0.25);
    EXPECT_EQ(series.rows(), 2u);
    EXPECT_EQ(series.written().back().step, 10);
}

// A stage that starts where an earlier one left the boundaries strained: its strain columns
// run from its first row (0 there), the cumulative ones from the first stage.
TEST_F(StageSeriesCsvTest, StrainsFromTheStageStartCumulativeApart) {
    const auto path = dir_ / "stage.csv";
    StageSeriesCsv series(path, full_layout());
    SeriesRow row;
    row.observation.has_stress = true;
    row.observation.stress = {1e5, 0, 0, 0, 1e5, 0, 0, 0, 1e5};
    row.observation.strain.normal = {0.15, 0.15, 0.17};  // after a consolidation
    row.observation.strain.shear = {0.0, 0.01, 0.0};
    series.write_row(row);
    row.step = 10;
    row.time = 1e-3;
    row.observation.strain.normal = {0.149, 0.149, 0.19};
    row.observation.strain.shear = {0.0, 0.03, 0.0};
    series.write_row(row);
    series.commit();
    const auto rows = table(path);
    const auto& names = rows[0];
    auto value = [&](std::size_t r, const std::string& name) {
        const auto at = std::find(names.begin(), names.end(), name) - names.begin();
        return std::stod(rows[r].at(static_cast<std::size_t>(at)));
    };
    for (const char* column : {"axial_strain", "eps_x", "eps_y", "eps_z", "eps_v", "eps_q",
                               "gamma_xy", "gamma_xz", "gamma_yz"})
        EXPECT_EQ(value(1, column), 0.0) << column;
    EXPECT_NEAR(value(2, "axial_strain"), 0.02, 1e-15);
    EXPECT_NEAR(value(2, "eps_x"), -0.001, 1e-15);
    EXPECT_NEAR(value(2, "eps_v"), 0.018, 1e-15);
    EXPECT_NEAR(value(2, "eps_q"), 2.0 / 3.0 * (0.02 + 0.001), 1e-15);
    EXPECT_NEAR(value(2, "gamma_xz"), 0.02, 1e-15);
    EXPECT_EQ(value(1, "axial_strain_cumulative"), 0.17);
    EXPECT_EQ(value(2, "axial_strain_cumulative"), 0.19);
    EXPECT_NEAR(value(2, "eps_v_cumulative"), 0.149 + 0.149 + 0.19, 1e-15);
}

}  // namespace
}  // namespace grainlab::io
