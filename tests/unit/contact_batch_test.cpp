// The batched contact law (engine/contact_batch.hpp) runs one pair per SIMD lane. Lane by
// lane it must give the bits of the law evaluated for that pair alone through the readers'
// path (engine/pair_kinematics.hpp, then Law::evaluate): forces, dashpot parts, moments,
// the updated history, the energies and the sliding flag. The pairs cover sticking and
// sliding contacts, new springs, springs to rotate and springs along the normal, both laws,
// unlike materials, a law without tangential stiffness, a deforming cell, a full batch and
// one whose lanes do not fill the SIMD width.
#include <gtest/gtest.h>

#include <vector>

#include "grainlab/contact/contact_model.hpp"
#include "grainlab/engine/contact_batch.hpp"
#include "grainlab/engine/pair_kinematics.hpp"
#include "support/property_fixtures.hpp"

namespace grainlab::engine {
namespace {

using contact::ContactHistory;
using testing::Random;

std::vector<contact::Material> two_materials(double second_shear_stiffness) {
    contact::Material a, b;
    a.density = 2650.0;
    a.restitution = 0.5;  // dashpots on
    a.friction = 0.25;
    a.normal_stiffness = a.shear_stiffness = 2e6;
    b.density = 2500.0;
    b.shear_modulus = 20e9;
    b.poisson_ratio = 0.25;
    b.restitution = 0.7;
    b.friction = 0.4;
    b.normal_stiffness = 1e6;
    b.shear_stiffness = second_shear_stiffness;
    return {a, b};
}

// A spring to start from (scale: about the contacts' normal force, in N): none, one within
// the slip limit, one well beyond it (the step slides), or one along the normal (no
// direction in the contact plane).
Vec3 starting_spring(Random& random, int kind, const Vec3& normal, double scale) {
    switch (kind % 4) {
        case 0: return {};
        case 1: return random.direction() * (0.05 * scale);
        case 2: return random.direction() * (20.0 * scale);
        default: return normal * scale;
    }
}

template <class Law, bool Affine>
void expect_lanes_match_pairs(const std::vector<contact::Material>& materials, std::size_t count,
                              std::uint64_t seed, bool slides_and_sticks = true) {
    const contact::PairTable<Law> table(materials);
    const boundary::VelocityGradient gradient{{-3.0, 1.5, 0.5}, {2.0, -1.0, 0.7}};
    const double time_step = 2e-7;
    Random random(seed);
    ContactBatch<Law> batch;
    batch.params = &table(0, 1);
    batch.density_i = materials[0].density;
    batch.density_j = materials[1].density;
    std::vector<ParticleStore> pairs(count);
    std::vector<ContactHistory> histories(count);
    for (std::size_t l = 0; l < count; ++l) {
        ParticleStore& p = pairs[l];
        const double ri = random.uniform(0.8e-3, 1.2e-3), rj = random.uniform(0.8e-3, 1.2e-3);
        // Axis-aligned normals in some lanes, so that a spring along the normal projects to
        // exactly nothing.
        const Vec3 normal = l % 5 == 0 ? Vec3{0, 0, 1} : random.direction();
        const double gap = random.uniform(1e-6, 2e-3) * (ri + rj);
        const Vec3 xi = random.in_cube(0.01);
        p.add_sphere(xi, ri, materials[0].density, 0, random.in_cube(0.2), random.in_cube(200.0));
        p.add_sphere(xi + normal * (ri + rj - gap), rj, materials[1].density, 1,
                     random.in_cube(0.2), random.in_cube(200.0));
        histories[l] = {starting_spring(random, static_cast<int>(l), normal, 1.0),
                        random.uniform(0.0, 1e-9)};

        const Vec3 branch = p.position[1] - p.position[0];
        batch.set_lane(batch.branch, l, branch);
        batch.set_lane(batch.velocity_gap, l, p.velocity[0] - p.velocity[1]);
        batch.set_lane(batch.spin_i, l, p.angular_velocity[0]);
        batch.set_lane(batch.spin_j, l, p.angular_velocity[1]);
        batch.set_lane(batch.affine_velocity, l, gradient.velocity(branch));
        batch.set_lane(batch.spring, l, histories[l].tangential_force);
        batch.spring_energy[l] = histories[l].tangential_strain_energy;
        batch.radius_i[l] = ri;
        batch.radius_j[l] = rj;
    }
    batch.count = count;
    batch.template evaluate<Affine, true, false>(time_step);

    int sliding = 0, sticking = 0;
    for (std::size_t l = 0; l < count; ++l) {
        SCOPED_TRACE(::testing::Message() << "lane " << l);
        const ParticleStore& p = pairs[l];
        const auto g = touching_pair(p, 0, 1, Vec3{});
        ASSERT_TRUE(g.has_value());
        const contact::ContactKinematics kin =
            pair_kinematics(p, 0, 1, *g, Affine ? &gradient : nullptr, time_step);
        ContactHistory h = histories[l];
        const contact::ContactResponse r = Law::evaluate(table(0, 1), kin, h);
        using Batch = ContactBatch<Law>;
        const auto lane = [l](const typename Batch::Columns3& column) {
            return Batch::lane(column, l);
        };
        // The dashpot columns hold single precision, as the per-particle sums take them.
        const auto float_lane = [l](const typename Batch::FloatColumns3& column) {
            return Vec3(Batch::lane(column, l));
        };
        const auto to_float = [](const Vec3& v) {
            return Vec3{static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
        };
        // Exact equality: the lanes must round as the pair-by-pair operations do.
        EXPECT_EQ(lane(batch.normal), g->normal);
        EXPECT_EQ(batch.overlap[l], g->overlap);
        EXPECT_EQ(batch.effective_radius[l], kin.effective_radius);
        EXPECT_EQ(lane(batch.force), r.force_on_i);
        EXPECT_EQ(float_lane(batch.dashpot), to_float(r.dashpot_on_i));
        EXPECT_EQ(lane(batch.torque_i), cross(g->normal, r.force_on_i) * g->arm_i);
        EXPECT_EQ(lane(batch.torque_j), cross(g->normal, r.force_on_i) * g->arm_j);
        EXPECT_EQ(float_lane(batch.dashpot_torque_i),
                  to_float(cross(g->normal, r.dashpot_on_i) * g->arm_i));
        EXPECT_EQ(float_lane(batch.dashpot_torque_j),
                  to_float(cross(g->normal, r.dashpot_on_i) * g->arm_j));
        // The dashpots' power is booked with the contact points' velocity the kicks see,
        // without the affine part.
        const contact::ContactKinematics kicks_kin =
            pair_kinematics(p, 0, 1, *g, nullptr, time_step);
        EXPECT_EQ(batch.dashpot_power[l], dot(r.dashpot_on_i, kicks_kin.relative_velocity));
        EXPECT_EQ(batch.normal_force[l], r.normal_force);
        EXPECT_EQ(batch.normal_stiffness[l], r.normal_stiffness);
        EXPECT_EQ(batch.normal_strain_energy[l], r.normal_strain_energy);
        EXPECT_EQ(batch.friction_step[l], r.friction_step);
        if constexpr (ContactBatch<Law>::books_stiffness_work)
            EXPECT_EQ(batch.stiffness_work[l], r.stiffness_work);
        else
            EXPECT_EQ(r.stiffness_work, 0.0);
        EXPECT_EQ(batch.sliding[l], r.sliding);
        EXPECT_EQ(lane(batch.spring), h.tangential_force);
        EXPECT_EQ(batch.spring_energy[l], h.tangential_strain_energy);
        (r.sliding ? sliding : sticking) += 1;
    }
    if (slides_and_sticks) {  // the cases are really both there
        EXPECT_GT(sliding, 0);
        EXPECT_GT(sticking, 0);
    } else {
        EXPECT_EQ(sliding, 0);
    }
}

TEST(ContactBatch, HertzMindlinLanesGiveThePairByPairBits) {
    const auto materials = two_materials(1e6);
    expect_lanes_match_pairs<contact::HertzMindlinLaw, false>(materials, contact_batch_capacity, 1);
    expect_lanes_match_pairs<contact::HertzMindlinLaw, false>(materials, 13, 2);
    expect_lanes_match_pairs<contact::HertzMindlinTotalLaw, false>(materials,
                                                                   contact_batch_capacity, 5);
    expect_lanes_match_pairs<contact::HertzMindlinTotalLaw, true>(materials, 11, 6);
}

TEST(ContactBatch, LanesGiveThePairByPairBitsInADeformingCell) {
    const auto materials = two_materials(1e6);
    expect_lanes_match_pairs<contact::HertzMindlinLaw, true>(materials, contact_batch_capacity, 3);
    expect_lanes_match_pairs<contact::LinearLaw, true>(materials, 7, 4);
}

TEST(ContactBatch, LinearLanesGiveThePairByPairBits) {
    expect_lanes_match_pairs<contact::LinearLaw, false>(two_materials(1e6), contact_batch_capacity,
                                                        5);
}

TEST(ContactBatch, LanesWithoutTangentialStiffnessKeepNoSpring) {
    // In series with a body of no shear stiffness, the contact has none (linear law).
    expect_lanes_match_pairs<contact::LinearLaw, false>(two_materials(0.0), contact_batch_capacity,
                                                        6, false);
}

}  // namespace
}  // namespace grainlab::engine
