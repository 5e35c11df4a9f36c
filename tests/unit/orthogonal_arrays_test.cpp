// Taguchi's standard arrays (campaign/orthogonal_arrays.hpp): each has its tabulated size
// and levels, every pair of columns holds every combination of levels equally often (the
// defining property), and L4, L8 and L9 are the tabulated arrays row for row (Phadke 1989,
// appendix C; levels 1-based there).
#include "grainlab/campaign/orthogonal_arrays.hpp"

#include <gtest/gtest.h>

#include <map>

namespace grainlab::campaign {
namespace {

TEST(OrthogonalArrays, EveryPairOfColumnsIsBalanced) {
    const std::map<std::string, std::pair<std::size_t, std::size_t>> runs_and_columns{
        {"L4", {4, 3}},   {"L8", {8, 7}},   {"L9", {9, 4}},  {"L12", {12, 11}},
        {"L16", {16, 15}}, {"L18", {18, 8}}, {"L27", {27, 13}}};
    for (const std::string& name : orthogonal_array_names()) {
        const OrthogonalArray a = orthogonal_array(name);
        ASSERT_EQ(a.rows.size(), runs_and_columns.at(name).first) << name;
        ASSERT_EQ(a.levels.size(), runs_and_columns.at(name).second) << name;
        for (std::size_t i = 0; i < a.levels.size(); ++i)
            for (std::size_t j = i + 1; j < a.levels.size(); ++j) {
                std::map<std::pair<int, int>, std::size_t> count;
                for (const auto& row : a.rows) {
                    ASSERT_GE(row[i], 0);
                    ASSERT_LT(row[i], a.levels[i]);
                    ++count[{row[i], row[j]}];
                }
                const std::size_t cells = static_cast<std::size_t>(a.levels[i] * a.levels[j]);
                ASSERT_EQ(count.size(), cells) << name << " columns " << i << ", " << j;
                for (const auto& [pair, n] : count)
                    EXPECT_EQ(n, a.rows.size() / cells) << name << " columns " << i << ", " << j;
            }
    }
}

TEST(OrthogonalArrays, L4L8AndL9AreTheTabulatedArrays) {
    const std::vector<std::vector<int>> l9{{1, 1, 1, 1}, {1, 2, 2, 2}, {1, 3, 3, 3},
                                           {2, 1, 2, 3}, {2, 2, 3, 1}, {2, 3, 1, 2},
                                           {3, 1, 3, 2}, {3, 2, 1, 3}, {3, 3, 2, 1}};
    const std::vector<std::vector<int>> l8{
        {1, 1, 1, 1, 1, 1, 1}, {1, 1, 1, 2, 2, 2, 2}, {1, 2, 2, 1, 1, 2, 2},
        {1, 2, 2, 2, 2, 1, 1}, {2, 1, 2, 1, 2, 1, 2}, {2, 1, 2, 2, 1, 2, 1},
        {2, 2, 1, 1, 2, 2, 1}, {2, 2, 1, 2, 1, 1, 2}};
    const std::vector<std::vector<int>> l4{{1, 1, 1}, {1, 2, 2}, {2, 1, 2}, {2, 2, 1}};
    for (const auto& [name, table] : {std::pair{"L4", l4}, {"L8", l8}, {"L9", l9}}) {
        const OrthogonalArray a = orthogonal_array(name);
        for (std::size_t r = 0; r < table.size(); ++r)
            for (std::size_t c = 0; c < table[r].size(); ++c)
                EXPECT_EQ(a.rows[r][c] + 1, table[r][c]) << name << " row " << r + 1;
    }
}

TEST(OrthogonalArrays, TheSmallestArrayThatHoldsTheFactors) {
    EXPECT_EQ(smallest_orthogonal_array(3, 0), "L4");
    EXPECT_EQ(smallest_orthogonal_array(4, 0), "L8");
    EXPECT_EQ(smallest_orthogonal_array(0, 4), "L9");  // paper 000's four factors
    EXPECT_EQ(smallest_orthogonal_array(1, 5), "L18");
    EXPECT_EQ(smallest_orthogonal_array(0, 8), "L27");
    EXPECT_EQ(smallest_orthogonal_array(0, 14), "");
    EXPECT_THROW(orthogonal_array("L5"), std::invalid_argument);
}

}  // namespace
}  // namespace grainlab::campaign
