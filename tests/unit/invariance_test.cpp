// Invariance properties of the contact laws and of the whole engine:
//  - swapping the two bodies of a contact gives equal and opposite forces and equal ledger
//    terms (relative 1e-14: the arithmetic is mirror-symmetric, so this is round-off only);
//  - permuting the storage order of a dense-ish random sample gives the same per-id forces,
//    motion and ledger after tens of steps with rebuilds (relative 1e-10: sums are taken in
//    a different order, so round-off, not bitwise);
//  - rigidly rotating the whole configuration (positions, velocities, spins, gravity, walls
//    and wall velocities) gives rotated forces and the same ledger after tens of steps with
//    friction and dashpots on (relative 1e-9). Local (Cundall) damping acts per Cartesian
//    component, so it is not rotation invariant and is off in that test.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/contact/hertz_mindlin_law.hpp"
#include "grainlab/contact/linear_law.hpp"
#include "grainlab/contact/material.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/property_fixtures.hpp"

namespace grainlab {
namespace {

using boundary::PeriodicBox;
using boundary::PlaneWall;
using contact::LawKind;
using contact::Material;
using testing::Random;
using testing::Rotation;

std::vector<Material> two_materials() {
    Material grain, other;
    grain.name = "grain";
    grain.friction = 0.5;
    grain.restitution = 0.7;  // contact dashpots on
    other.name = "other";
    other.shear_modulus = 8e9;
    other.poisson_ratio = 0.3;
    other.normal_stiffness = 3e6;
    other.shear_stiffness = 2e6;
    other.friction = 0.3;
    other.restitution = 0.8;
    return {grain, other};
}

const char* law_name(LawKind law) { return law == LawKind::linear ? "linear" : "hertz_mindlin"; }

// ---------------------------------------------------------------------------------------
// Swapping the bodies of one contact.

template <class Law>
void expect_law_is_swap_antisymmetric() {
    const auto materials = two_materials();
    const auto ij = Law::pair(materials[0], materials[1]);
    const auto ji = Law::pair(materials[1], materials[0]);
    Random rng(51);
    contact::ContactHistory h_ij{}, h_ji{};
    Vec3 n = rng.direction();
    double overlap = 3e-6;
    std::size_t sliding = 0;
    for (int step = 0; step < 300; ++step) {
        n = n + rng.direction() * 0.05;
        n *= 1.0 / norm(n);
        overlap = std::max(3e-7, overlap * (1.0 + 0.1 * rng.uniform(-1.0, 1.0)));
        const Vec3 v = rng.direction() * (overlap / 1e-7 * std::pow(10.0, rng.uniform(-3.0, 0.3)));
        const contact::ContactKinematics k_ij{n, overlap, 6e-4, 2e-5, v, 1e-7};
        const contact::ContactKinematics k_ji{-n, overlap, 6e-4, 2e-5, -v, 1e-7};
        const contact::ContactResponse a = Law::evaluate(ij, k_ij, h_ij);
        const contact::ContactResponse b = Law::evaluate(ji, k_ji, h_ji);
        const double force_scale = norm(a.force_on_i) + 1e-300;
        EXPECT_LE(norm(a.force_on_i + b.force_on_i), 1e-14 * force_scale) << Law::name << step;
        EXPECT_NEAR(a.normal_force, b.normal_force, 1e-14 * a.normal_force);
        EXPECT_NEAR(a.normal_strain_energy, b.normal_strain_energy, 1e-14 * a.normal_strain_energy);
        const double energy_scale =
            std::abs(a.tangential_energy_step) + std::abs(a.friction_step) + 1e-300;
        EXPECT_NEAR(a.tangential_energy_step, b.tangential_energy_step, 1e-14 * energy_scale);
        EXPECT_NEAR(a.friction_step, b.friction_step, 1e-14 * energy_scale);
        EXPECT_EQ(a.sliding, b.sliding);
        // The history is the force on body i, so it must be stored with the opposite sign.
        EXPECT_LE(norm(h_ij.tangential_force + h_ji.tangential_force),
                  1e-14 * norm(h_ij.tangential_force) + 1e-300);
        EXPECT_NEAR(h_ij.tangential_strain_energy, h_ji.tangential_strain_energy,
                    1e-14 * std::abs(h_ij.tangential_strain_energy) + 1e-300);
        sliding += a.sliding;
    }
    EXPECT_GT(sliding, 20u);
}

TEST(SwapInvariance, ContactLawsAreAntisymmetricInTheBodies) {
    expect_law_is_swap_antisymmetric<contact::HertzMindlinLaw>();
    expect_law_is_swap_antisymmetric<contact::LinearLaw>();
}

// Per-id copies of the state of a Simulation (its storage order is its own business).
struct IdState {
    std::vector<Vec3> position, velocity, angular_velocity, force, torque;
};

IdState by_id(const ParticleStore& p) {
    IdState s;
    for (auto* v : {&s.position, &s.velocity, &s.angular_velocity, &s.force, &s.torque})
        v->assign(p.size(), Vec3{});
    for (std::size_t i = 0; i < p.size(); ++i) {
        const ParticleId id = p.id[i];
        s.position[id] = p.position[i];
        s.velocity[id] = p.velocity[i];
        s.angular_velocity[id] = p.angular_velocity[i];
        s.force[id] = p.force[i];
        s.torque[id] = p.torque[i];
    }
    return s;
}

double largest(const std::vector<Vec3>& values) {
    double m = 0.0;
    for (const Vec3& v : values) m = std::max(m, norm(v));
    return m;
}

void expect_same_ledger(const energy::EnergyLedger& a, const energy::EnergyLedger& b,
                        double tolerance, const char* what) {
    const double scale = std::max(a.largest_term(), b.largest_term());
    ASSERT_GT(scale, 0.0);
    const auto va = a.values(), vb = b.values();
    for (std::size_t k = 0; k < va.size(); ++k)
        EXPECT_NEAR(va[k], vb[k], tolerance * scale)
            << what << ": " << energy::EnergyLedger::column_names[k];
}

engine::SimulationSettings settings_for(LawKind law, const std::vector<Material>& materials,
                                        const ParticleStore& p, double skin) {
    engine::SimulationSettings s;
    s.time_step = 0.2 * engine::estimate_time_step(law, materials, p).stable;
    s.skin = skin;
    return s;
}

// Two unlike spheres in an oblique, spinning, frictional and damped collision, stored in
// either order. Both are within one cell, so the stable sort keeps the given order and the
// contact is evaluated as (a, b) in one run and as (b, a) in the other.
TEST(SwapInvariance, SwappedStorageOfAColliderPairGivesMirroredContact) {
    for (const LawKind law : {LawKind::hertz_mindlin, LawKind::linear}) {
        const double ra = 1e-3, rb = 2.5e-3;
        ParticleStore forward;
        forward.add_sphere({0, 0, 0}, ra, 2650.0, 0, {0.4, 0.1, -0.05}, {30, -80, 10});
        const Vec3 towards_b = Vec3{1.0, 0.25, -0.1} * (1.0 / norm(Vec3{1.0, 0.25, -0.1}));
        forward.add_sphere(towards_b * (ra + rb + 2e-6), rb, 2000.0, 1, {-0.3, 0.05, 0.1},
                           {-5, 20, 60});
        ParticleStore backward = forward;
        const std::array<std::size_t, 2> swap{1, 0};
        backward.permute(swap);
        const auto materials = two_materials();
        const auto settings = settings_for(law, materials, forward, 0.0);
        engine::Simulation a(forward, materials, law, settings);
        engine::Simulation b(backward, materials, law, settings);
        ASSERT_EQ(a.pair_contacts().size(), 1u);
        ASSERT_EQ(b.pair_contacts().size(), 1u);
        ASSERT_NE(a.particles().id[a.pair_contacts().first(0)],
                  b.particles().id[b.pair_contacts().first(0)]);

        double strain_peak = 0.0;
        for (int step = 0; step < 400; ++step) {
            a.step();
            b.step();
            const IdState sa = by_id(a.particles()), sb = by_id(b.particles());
            const double f = largest(sa.force) + 1e-300, t = largest(sa.torque) + 1e-300;
            for (int id = 0; id < 2; ++id) {
                EXPECT_LE(norm(sa.force[id] - sb.force[id]), 1e-14 * f) << law_name(law) << step;
                EXPECT_LE(norm(sa.torque[id] - sb.torque[id]), 1e-14 * t) << law_name(law) << step;
                EXPECT_LE(norm(sa.velocity[id] - sb.velocity[id]), 1e-14 * 0.5);
            }
            expect_same_ledger(a.ledger(), b.ledger(), 1e-14, law_name(law));
            strain_peak = std::max(strain_peak, a.ledger().E_strain_n);
        }
        // The collision happened, slid and ended.
        EXPECT_GT(strain_peak, 0.0);
        EXPECT_GT(a.ledger().E_friction, 0.0);
        EXPECT_EQ(a.ledger().E_strain_n, 0.0);
    }
}

// ---------------------------------------------------------------------------------------
// Whole-configuration invariances.

struct Sample {
    ParticleStore particles;
    std::optional<PeriodicBox> box;
    std::vector<PlaneWall> walls;
    Vec3 gravity;
    double skin = 0.0;
    bool onset_forces = false;  // [simulation] contact_onset = "balanced"
};

// A jittered cubic lattice whose spacing is slightly below the largest diameter, so about
// one bond in eight starts with an overlap of up to ~1.5% of a radius, and random
// velocities and spins: collisions, sliding and rebuilds within tens of steps. Two
// materials are mixed at random.
Sample lattice_sample(int per_side, std::uint64_t seed, double speed) {
    Random rng(seed);
    Sample s;
    const double r = 1e-3, spacing = 1.985 * r;
    for (int k = 0; k < per_side; ++k)
        for (int j = 0; j < per_side; ++j)
            for (int i = 0; i < per_side; ++i) {
                const Vec3 x = Vec3{i + 0.5, j + 0.5, k + 0.5} * spacing + rng.in_cube(0.005 * r);
                const double radius = r * rng.uniform(0.97, 1.0);
                const std::uint16_t material = rng.uniform() < 0.3 ? 1 : 0;
                s.particles.add_sphere(x, radius, 2650.0, material, rng.in_cube(speed),
                                       rng.in_cube(speed / r));
            }
    s.skin = 0.01 * r;
    return s;
}

// Wall positions that just touch the outer layer of a lattice_sample with `per_side`
// particles a side: the largest spheres overlap them by up to 0.005 radii.
double first_layer() { return 0.5 * 1.985e-3; }
double last_layer(int per_side) { return (per_side - 0.5) * 1.985e-3; }
constexpr double touching = 0.995e-3;

engine::Simulation make_simulation(const Sample& s, LawKind law, engine::DampingSettings damping) {
    const auto materials = two_materials();
    auto settings = settings_for(law, materials, s.particles, s.skin);
    settings.gravity = s.gravity;
    settings.damping = damping;
    settings.onset_forces = s.onset_forces;
    return engine::Simulation(s.particles, materials, law, settings, s.box, s.walls);
}

// Difference of two positions, taken through the periodic box where there is one (a
// rebuild wraps positions; round-off may put the same particle on either side of a face).
Vec3 position_difference(const Vec3& a, const Vec3& b, const std::optional<PeriodicBox>& box) {
    Vec3 d = a - b;
    if (box)
        for (int k = 0; k < 3; ++k)
            if (box->periodic[k]) d[k] -= box->length[k] * std::nearbyint(d[k] / box->length[k]);
    return d;
}

void expect_permutation_invariance(const Sample& s, LawKind law, engine::DampingSettings damping,
                                   int steps) {
    Random rng(61);
    std::vector<std::size_t> order(s.particles.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng.engine());
    Sample permuted = s;
    permuted.particles.permute(order);

    engine::Simulation a = make_simulation(s, law, damping);
    engine::Simulation b = make_simulation(permuted, law, damping);
    for (int step = 0; step < steps; ++step) {
        a.step(step + 1 == steps);
        b.step(step + 1 == steps);
    }
    const IdState sa = by_id(a.particles()), sb = by_id(b.particles());
    const double f = largest(sa.force), t = largest(sa.torque);
    const double v = largest(sa.velocity), w = largest(sa.angular_velocity);
    for (std::size_t id = 0; id < sa.force.size(); ++id) {
        EXPECT_LE(norm(sa.force[id] - sb.force[id]), 1e-10 * f) << law_name(law) << " id " << id;
        EXPECT_LE(norm(sa.torque[id] - sb.torque[id]), 1e-10 * t) << law_name(law) << " id " << id;
        EXPECT_LE(norm(sa.velocity[id] - sb.velocity[id]), 1e-10 * v);
        EXPECT_LE(norm(sa.angular_velocity[id] - sb.angular_velocity[id]), 1e-10 * w);
        EXPECT_LE(norm(position_difference(sa.position[id], sb.position[id], s.box)), 1e-10 * 1e-3);
    }
    expect_same_ledger(a.ledger(), b.ledger(), 1e-10, law_name(law));
    const auto& oa = a.observation();
    const auto& ob = b.observation();
    EXPECT_EQ(oa.contacts, ob.contacts);
    double stress_scale = 0.0;
    for (double x : oa.stress) stress_scale = std::max(stress_scale, std::abs(x));
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(oa.stress[k], ob.stress[k], 1e-10 * stress_scale);
    for (std::size_t w = 0; w < a.wall_forces().size(); ++w)
        EXPECT_LE(norm(a.wall_forces()[w] - b.wall_forces()[w]), 1e-10 * f);

    // The runs did what the test is about: contacts, sliding, rebuilds with re-sorting.
    EXPECT_GT(oa.contacts, s.particles.size() / 10);
    EXPECT_GT(a.ledger().E_friction, 0.0);
    EXPECT_GE(a.neighbor_builds(), 3u);
    EXPECT_GE(b.neighbor_builds(), 3u);
}

TEST(PermutationInvariance, PeriodicSampleGivesSamePerIdResults) {
    for (const LawKind law : {LawKind::hertz_mindlin, LawKind::linear}) {
        Sample s = lattice_sample(6, 62, 0.0);
        const double side = 6 * 1.985e-3;
        s.box = PeriodicBox{{0, 0, 0}, {side, side, side}, {true, true, true}};
        // Speeds that cover about two skins in the run: several rebuilds.
        const auto dt = settings_for(law, two_materials(), s.particles, s.skin).time_step;
        const double speed = 2.0 * s.skin / (60 * dt);
        s = lattice_sample(6, 62, speed);
        s.box = PeriodicBox{{0, 0, 0}, {side, side, side}, {true, true, true}};
        engine::DampingSettings damping;
        damping.local_coefficient = 0.1;  // per particle: order independent
        damping.viscous_rate = 50.0;
        expect_permutation_invariance(s, law, damping, 60);
        s.onset_forces = true;  // solved on the loops' sums, added after: order independent
        expect_permutation_invariance(s, law, damping, 60);
    }
}

TEST(PermutationInvariance, WalledSampleUnderGravityGivesSamePerIdResults) {
    for (const LawKind law : {LawKind::hertz_mindlin, LawKind::linear}) {
        const double side = 5 * 1.985e-3;
        Sample probe = lattice_sample(5, 63, 0.0);
        const auto dt = settings_for(law, two_materials(), probe.particles, probe.skin).time_step;
        Sample s = lattice_sample(5, 63, 2.0 * probe.skin / (60 * dt));
        // Periodic along x and y, a floor that rises and a fixed roof along z.
        s.box = PeriodicBox{{0, 0, 0}, {side, side, side}, {true, true, false}};
        s.walls = {
            testing::plane_wall("floor", {0, 0, first_layer() - touching}, {0, 0, 1}, {0, 0, 0.05},
                                1),
            testing::plane_wall("roof", {0, 0, last_layer(5) + touching}, {0, 0, -1}, {}, 1)};
        s.gravity = {0, 0, -9.81};
        expect_permutation_invariance(s, law, {}, 60);
        s.onset_forces = true;
        expect_permutation_invariance(s, law, {}, 60);
    }
}

// Rotating everything by Q maps every force to Q F and leaves every energy unchanged.
TEST(RotationInvariance, RotatedConfigurationGivesRotatedForcesAndSameLedger) {
    for (const LawKind law : {LawKind::hertz_mindlin, LawKind::linear})
        for (const bool onset_forces : {false, true}) {
            Sample probe = lattice_sample(5, 71, 0.0);
            const auto dt =
                settings_for(law, two_materials(), probe.particles, probe.skin).time_step;
            Sample s = lattice_sample(5, 71, 2.0 * probe.skin / (40 * dt));
            s.onset_forces = onset_forces;
            // An open box: a rising floor that touches the bottom layer, two side walls and
            // gravity along -z; one side wall moves in.
            s.walls = {
                testing::plane_wall("floor", {0, 0, first_layer() - touching}, {0, 0, 1},
                                    {0, 0, 0.05}, 1),
                testing::plane_wall("left", {first_layer() - touching, 0, 0}, {1, 0, 0},
                                    {0.02, 0, 0}, 1),
                testing::plane_wall("back", {0, last_layer(5) + touching, 0}, {0, -1, 0}, {}, 0)};
            s.gravity = {0, 0, -9.81};

            Random rng(72);
            const Rotation q = Rotation::random(rng);
            Sample rotated = s;
            for (std::size_t i = 0; i < s.particles.size(); ++i) {
                rotated.particles.position[i] = q(s.particles.position[i]);
                rotated.particles.velocity[i] = q(s.particles.velocity[i]);
                rotated.particles.angular_velocity[i] = q(s.particles.angular_velocity[i]);
            }
            for (auto& w : rotated.walls) {
                w.point = q(w.point);
                w.normal = q(w.normal);
                w.velocity = q(w.velocity);
            }
            rotated.gravity = q(s.gravity);

            engine::DampingSettings damping;
            damping.viscous_rate = 50.0;  // isotropic, so rotation invariant (local damping is not)
            engine::Simulation a = make_simulation(s, law, damping);
            engine::Simulation b = make_simulation(rotated, law, damping);
            for (int step = 0; step < 40; ++step) {
                a.step();
                b.step();
            }
            const IdState sa = by_id(a.particles()), sb = by_id(b.particles());
            const double f = largest(sa.force), t = largest(sa.torque);
            const double v = largest(sa.velocity), w = largest(sa.angular_velocity);
            for (std::size_t id = 0; id < sa.force.size(); ++id) {
                EXPECT_LE(norm(q(sa.force[id]) - sb.force[id]), 1e-9 * f) << law_name(law) << id;
                EXPECT_LE(norm(q(sa.torque[id]) - sb.torque[id]), 1e-9 * t) << law_name(law) << id;
                EXPECT_LE(norm(q(sa.velocity[id]) - sb.velocity[id]), 1e-9 * v);
                EXPECT_LE(norm(q(sa.angular_velocity[id]) - sb.angular_velocity[id]), 1e-9 * w);
                EXPECT_LE(norm(q(sa.position[id]) - sb.position[id]), 1e-9 * 1e-3);
            }
            for (std::size_t k = 0; k < s.walls.size(); ++k)
                EXPECT_LE(norm(q(a.wall_forces()[k]) - b.wall_forces()[k]), 1e-9 * f);
            expect_same_ledger(a.ledger(), b.ledger(), 1e-9, law_name(law));

            // Friction, dashpots, walls and rebuilds were all exercised.
            EXPECT_GT(a.ledger().E_friction, 0.0);
            EXPECT_GT(a.ledger().E_damp_contact, 0.0);
            EXPECT_NE(a.ledger().W_boundary, 0.0);
            EXPECT_GE(a.neighbor_builds(), 2u);
            double wall_load = 0.0;
            for (const Vec3& fw : a.wall_forces()) wall_load += norm(fw);
            EXPECT_GT(wall_load, 0.0);
        }
}

}  // namespace
}  // namespace grainlab
