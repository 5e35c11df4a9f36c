// The neighbour grid's cell counts and indices (neighbor/cell_size.hpp, clamped_cells): a
// value within the range converts as before (the floor of a cell coordinate), and one far
// outside it, infinite or not a number (a coordinate of 1e40 m, or a forged saved state) is
// clamped before the conversion to int instead of overflowing it.
#include "grainlab/neighbor/cell_size.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace grainlab::neighbor {
namespace {

TEST(ClampedCells, InRangeValuesConvertAndOthersAreClamped) {
    EXPECT_EQ(clamped_cells(0.0, 0, 9), 0);
    EXPECT_EQ(clamped_cells(3.0, 0, 9), 3);
    EXPECT_EQ(clamped_cells(9.0, 0, 9), 9);
    EXPECT_EQ(clamped_cells(-1.0, 0, 9), 0);
    EXPECT_EQ(clamped_cells(1e40, 0, 9), 9);
    EXPECT_EQ(clamped_cells(-1e40, 0, 9), 0);
    EXPECT_EQ(clamped_cells(std::numeric_limits<double>::infinity(), 1, 1 << 30), 1 << 30);
    EXPECT_EQ(clamped_cells(std::nan(""), 1, 1 << 30), 1);
    EXPECT_EQ(clamped_cells(std::floor(4e46 / 2e-3), 1, 1 << 30), 1 << 30);
}

}  // namespace
}  // namespace grainlab::neighbor
