// The walls' sweep by chunks of the pair list (engine/wall_set.hpp): two sweeps that each
// cover some of the chunks, as two ranks make them, give together the bits of one sweep over
// all of them (each wall's force, stiffness and contact count, each chunk's tally, each
// particle's force and each contact's history), and each wall's sums are its contacts'.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <span>
#include <variant>
#include <vector>

#include "grainlab/contact/contact_model.hpp"
#include "grainlab/engine/wall_set.hpp"
#include "grainlab/neighbor/wall_candidates.hpp"

namespace grainlab::engine {
namespace {

template <class T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Forty spheres on a line in a corner between a floor (z = 0) and a side wall (x = 0), each
// pressed into one or both, moving and spinning so that the springs load.
struct Corner {
    ParticleStore p;
    WallSet<boundary::PlaneWall> set;

    Corner() {
        for (int k = 0; k < 40; ++k) {
            const double r = 1e-3 * (1.0 + 0.01 * (k % 7));
            const double x = k % 3 == 0 ? 0.99 * r : 3e-3 * (k + 1);
            p.add_sphere({x, 2.5e-3 * k, 0.995 * r}, r, 2650.0, 0, {0.01 * (k % 5), -0.02, 0.0},
                         {0.0, 3.0 * (k % 4), 0.0});
        }
        p.force.assign(p.size(), {});
        p.torque.assign(p.size(), {});
        set.walls = {boundary::PlaneWall("floor", {0, 0, 0}, {0, 0, 1}),
                     boundary::PlaneWall("side", {0, 0, 0}, {1, 0, 0})};
        neighbor::build_wall_candidates(p, set.walls, 1e-4, neighbor::SavedWallHistory{},
                                        set.contacts);
    }
};

// Sweeps chunks [begin, end) of the bounds `first_body` twice (the second step loads further
// the springs the first one made).
void sweep(Corner& c, std::span<const std::uint32_t> first_body, std::size_t begin, std::size_t end,
           std::vector<ContactTally>& tallies) {
    const std::vector<contact::Material> materials(1);
    const contact::ContactModel model =
        contact::make_contact_model(contact::LawKind::linear, materials);
    for (int step = 0; step < 2; ++step) {
        tallies.assign(first_body.size() - 1, ContactTally{});
        const WallChunks chunks{first_body, begin, end, tallies};
        std::visit(
            [&](const auto& table) {
                wall_forces(table, c.p, c.set, 1e-6, chunks, nullptr, true, 0);
            },
            model);
    }
}

TEST(WallChunkSums, TwoSweepsOfSomeChunksEachGiveTheBitsOfOneOverAll) {
    const std::array<std::uint32_t, 4> first_body{0, 13, 27, 40};
    Corner whole, left, right;
    std::vector<ContactTally> whole_tallies, left_tallies, right_tallies;
    sweep(whole, first_body, 0, 3, whole_tallies);
    sweep(left, first_body, 0, 1, left_tallies);    // one rank's chunk 0
    sweep(right, first_body, 1, 3, right_tallies);  // the other's chunks 1 and 2
    whole.set.add_chunk_sums();

    // What share_wall_sweep does: each chunk's row from the sweep that covered it.
    const std::size_t n = whole.set.size();
    Corner& merged = left;
    for (std::size_t k = n; k < 3 * n; ++k) merged.set.chunk_sums[k] = right.set.chunk_sums[k];
    merged.set.add_chunk_sums();
    for (std::size_t w = 0; w < n; ++w) {
        EXPECT_TRUE(same_bits(merged.set.force[w], whole.set.force[w])) << w;
        EXPECT_TRUE(same_bits(merged.set.stiffness[w], whole.set.stiffness[w])) << w;
        EXPECT_EQ(merged.set.contact_count[w], whole.set.contact_count[w]) << w;
    }
    for (std::size_t c = 0; c < 3; ++c) {
        const ContactTally& t = c == 0 ? left_tallies[c] : right_tallies[c];
        EXPECT_TRUE(same_bits(t.strain_normal, whole_tallies[c].strain_normal)) << c;
        EXPECT_TRUE(same_bits(t.friction_step, whole_tallies[c].friction_step)) << c;
        EXPECT_TRUE(same_bits(t.stress_sum, whole_tallies[c].stress_sum)) << c;
    }
    // Each particle's force and each of its contacts' history on the sweep of its chunk;
    // the other sweep left them alone.
    for (std::uint32_t i = 0; i < whole.p.size(); ++i) {
        const Corner& own = i < first_body[1] ? left : right;
        const Corner& other = i < first_body[1] ? right : left;
        EXPECT_TRUE(same_bits(own.p.force[i], whole.p.force[i])) << i;
        EXPECT_EQ(other.p.force[i], Vec3{}) << i;
    }
    for (std::size_t k = 0; k < whole.set.contacts.size(); ++k) {
        const Corner& own = whole.set.contacts.particle[k] < first_body[1] ? left : right;
        EXPECT_TRUE(same_bits(own.set.contacts.history[k], whole.set.contacts.history[k])) << k;
    }

    // Both walls carry load, both chunk sets, and each wall's sums are its contacts': the
    // floor holds every sphere, the side every third.
    EXPECT_EQ(whole.set.contact_count[0], 40u);
    EXPECT_EQ(whole.set.contact_count[1], 14u);
    // One contact stiffness k for all (one material, the linear law): F = k sum (r - z).
    const double k = whole.set.stiffness[0] / 40.0;
    double floor_load = 0.0;
    for (std::uint32_t i = 0; i < whole.p.size(); ++i)
        floor_load += k * (whole.p.radius[i] - whole.p.position[i].z);
    EXPECT_NEAR(whole.set.force[0].force.z / floor_load, 1.0, 1e-12);
    for (const ContactTally& t : whole_tallies) EXPECT_GT(t.strain_tangential, 0.0);
}

}  // namespace
}  // namespace grainlab::engine
