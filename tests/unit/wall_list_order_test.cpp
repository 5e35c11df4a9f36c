// A restored wall candidate list must be in the order the list build makes, by wall, then
// particle, then feature (neighbor/wall_candidates.hpp): the force loop books each contact
// to its particle's chunk by that order, and resolves a particle's features as one ascending
// run (neighbor/contact_list_checks.hpp).
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <utility>

#include "grainlab/neighbor/contact_list_checks.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::neighbor {
namespace {

std::optional<std::string> check(const WallContacts& c) {
    return wall_list_inconsistency(c, 10, 2, [](std::size_t) { return std::size_t{4}; });
}

TEST(WallListOrder, TheBuildsOrderPassesAndAnyOtherIsRefused) {
    WallContacts built;
    for (auto [i, w, f] :
         {std::tuple{1u, 0, 0u}, {1u, 0, 3u}, {4u, 0, 1u}, {0u, 1, 0u}, {9u, 1, 2u}})
        built.add(i, static_cast<std::uint16_t>(w), f);
    EXPECT_EQ(check(built), std::nullopt);

    const auto swapped = [&](std::size_t k) {  // candidates k and k + 1 exchanged
        WallContacts c = built;
        std::swap(c.particle[k], c.particle[k + 1]);
        std::swap(c.wall[k], c.wall[k + 1]);
        std::swap(c.feature[k], c.feature[k + 1]);
        return c;
    };
    for (std::size_t k = 0; k + 1 < built.size(); ++k) {
        const auto wrong = check(swapped(k));
        ASSERT_TRUE(wrong.has_value()) << k;
        EXPECT_NE(wrong->find("out of order at " + std::to_string(k + 1)), std::string::npos)
            << *wrong;
    }
    WallContacts twice = built;  // one feature of one particle listed twice
    twice.add(9, 1, 2);
    EXPECT_NE(check(twice).value_or("").find("out of order at 5"), std::string::npos);
}

}  // namespace
}  // namespace grainlab::neighbor
