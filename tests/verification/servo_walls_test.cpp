// Issue 3 tests 1 to 3 for wall-bounded samples: an elastic packing compressed and released
// by servo walls gives back the walls' work; stress servos reach 100 kPa and 1 MPa
// within 1% and hold them within 1% while the sample is compressed axially at a constant
// platen velocity, and the ledger closes to 1e-6 of the boundary work through the isotropic
// and the axial compression: a cube in six plane walls (three fixed, three servo, paper 000)
// and a cylinder with platens and a radial servo wall (paper 001).
#include <gtest/gtest.h>

#include <sstream>

#include <algorithm>
#include <cmath>
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/lattice_packing.hpp"
#include "support/test_materials.hpp"

namespace grainlab {
namespace {

using boundary::CylinderWall;
using boundary::PlaneWall;

// Walls are frictionless, as in paper 000, so each one carries only normal stress.
// Soft grains (G = 1 GPa) keep the test short; the servo does not care.
const testing::GrainSpec soft{.shear_modulus = 1e9};
contact::Material grains() { return testing::grain(soft); }
std::vector<contact::Material> materials() { return testing::grain_and_frictionless_wall(soft); }

boundary::WallServo servo(double target) {
    boundary::WallServo s;
    s.active = true;
    s.target_stress = target;
    s.max_speed = 0.2;
    return s;
}

struct Rig {
    engine::Simulation sim;
    std::size_t axial_wall;  // index of the loading platen among the plane walls
};

// A gas on a jittered lattice (spacing 2.3 radii) or, with `spacing` below 2, a jammed packing.
testing::LatticeSample lattice(double spacing = 2.3, double jitter = 0.1) {
    testing::LatticeSpec spec;
    spec.cells_per_side = 8;
    spec.spacing_ratio = spacing;
    spec.jitter_ratio = jitter;
    return testing::lattice_sample(spec);
}

engine::SimulationSettings settings(const ParticleStore& p) {
    engine::SimulationSettings s;
    s.time_step = 0.2 * engine::estimate_time_step(contact::LawKind::hertz_mindlin, {grains()}, p).stable;
    s.damping.local_coefficient = 0.3;
    return s;
}

Rig cube(double target, const testing::LatticeSample& sample = lattice()) {
    const double side = sample.box.length.x, gap = 1e-4;
    std::vector<PlaneWall> walls;
    for (int a = 0; a < 3; ++a) {
        Vec3 n{};
        n[a] = 1.0;
        Vec3 lo{}, hi{};
        lo[a] = -gap;
        hi[a] = side + gap;
        walls.push_back({std::string("min") + "xyz"[a], lo, n, {}, 1, {}});
        walls.push_back({std::string("max") + "xyz"[a], hi, -n, {}, 1, servo(target)});
    }
    return {engine::Simulation(sample.particles, materials(), contact::LawKind::hertz_mindlin,
                               settings(sample.particles), std::nullopt, walls),
            5};
}

Rig cylinder(double target) {
    const auto sample = lattice();
    const double side = sample.box.length.x, gap = 1e-4;
    const Vec3 axis{0.5 * side, 0.5 * side, 0.0};
    const double radius = 0.5 * side * std::sqrt(2.0) + 2e-3;  // encloses the lattice
    std::vector<PlaneWall> platens{{"bottom", {0, 0, -gap}, {0, 0, 1}, {}, 1, {}},
                                   {"top", {0, 0, side + gap}, {0, 0, -1}, {}, 1, servo(target)}};
    std::vector<CylinderWall> cell{{"cell", axis, radius, 0.0, 1, servo(target)}};
    return {engine::Simulation(sample.particles, materials(), contact::LawKind::hertz_mindlin,
                               settings(sample.particles), std::nullopt, platens, cell),
            1};
}

// Lateral stress measured by each servo wall: its force over its current area.
std::vector<double> lateral_stresses(const engine::Simulation& sim, std::size_t axial) {
    std::vector<double> out;
    const auto g = sim.geometry();
    for (std::size_t w = 0; w < sim.walls().size(); ++w) {
        const auto& wall = sim.walls()[w];
        if (!wall.servo.active || w == axial) continue;
        int sign = 0;
        const int axis = *engine::aligned_axis(wall.normal, sign);
        out.push_back(wall.compression_force(sim.plane_walls().force[w]) / *g.face_area(axis));
    }
    for (std::size_t w = 0; w < sim.cylinders().size(); ++w) {
        const auto& c = sim.cylinders()[w];
        out.push_back(c.compression_force(sim.cylinder_walls().force[w]) / c.area(*g.extent[2]));
    }
    return out;
}

double axial_stress(const engine::Simulation& sim, std::size_t axial) {
    const auto& wall = sim.walls()[axial];
    return wall.compression_force(sim.plane_walls().force[axial]) / *sim.geometry().face_area(2);
}

void set_targets(engine::Simulation& sim, double target) {
    for (auto& w : sim.walls())
        if (w.servo.active) w.servo.target_stress = target;
    for (auto& c : sim.cylinders()) c.servo.target_stress = target;
}

// The largest |energy_error| seen while a stage runs, over the boundary work at its end
// (paper 002 eq 12 with the walls' work, eq 5). The work of a stage starts at zero, so a
// ratio to the work done so far is meaningless in its first steps (as paper 002 notes of its
// Fig. 5); the stage's own work is the scale.
struct StageBalance {
    double worst_error = 0.0;
    void watch(const energy::EnergyLedger& l) {
        worst_error = std::max(worst_error, std::abs(l.error()));
    }
    double relative(const energy::EnergyLedger& l) const { return worst_error / l.W_boundary; }
};

// Steps until every servo is within 0.5% of `target` and the translational kinetic energy
// is below `rest` of the stored energy (rattlers touching frictionless walls alone keep the
// spin they had, which loads nothing). False when `max_steps` pass first.
bool consolidate(Rig& rig, double target, double rest, int max_steps, StageBalance& balance) {
    auto& sim = rig.sim;
    for (int k = 0; k < max_steps; ++k) {
        sim.step();
        balance.watch(sim.ledger());
        if (k % 100) continue;
        bool reached = std::abs(axial_stress(sim, rig.axial_wall) / target - 1.0) < 0.005 &&
                       sim.ledger().E_kin_t < rest * sim.ledger().stored();
        for (double s : lateral_stresses(sim, rig.axial_wall))
            reached = reached && std::abs(s / target - 1.0) < 0.005;
        if (reached) return true;
    }
    return false;
}

// Issue 3 tests 2 and 3 on one sample, as a laboratory sample is tested: the gas is first
// packed dense at half the target with a preparation friction of 0.1, then brought to rest
// there with the grains' friction 0.3 (not judged). Then, with local damping, each stage with
// its ledger reset:
// 1. an isotropic compression to the target by the servos (capped at 0.01 m/s, a strain rate
//    of about 0.5 /s) until the sample is at rest;
// 2. a drained axial compression to 1% at a constant platen velocity while the lateral
//    servos hold the target.
// Each stage keeps |energy_error| below 1e-6 of its boundary work.
void check_servo(Rig rig, double target) {
    auto& sim = rig.sim;
    const auto test_materials = sim.materials();
    auto preparation = test_materials;
    preparation[0].friction = 0.1;
    sim.set_materials(preparation);
    set_targets(sim, 0.5 * target);
    StageBalance unjudged;
    ASSERT_TRUE(consolidate(rig, 0.5 * target, 1e-3, 80000, unjudged));

    sim.set_materials(test_materials);
    ASSERT_TRUE(consolidate(rig, 0.5 * target, 1e-4, 80000, unjudged));  // at rest
    sim.reset_ledger();
    set_targets(sim, target);
    for (auto& w : sim.walls()) w.servo.max_speed = 0.01;
    for (auto& c : sim.cylinders()) c.servo.max_speed = 0.01;
    StageBalance isotropic;
    ASSERT_TRUE(consolidate(rig, target, 1e-4, 80000, isotropic));
    EXPECT_LT(isotropic.relative(sim.ledger()), 1e-6) << "isotropic compression";

    // A stiffer servo during shear keeps the lateral stress within 1% on this small sample.
    for (auto& w : sim.walls()) w.servo.relaxation = 0.8;
    for (auto& c : sim.cylinders()) c.servo.relaxation = 0.8;
    auto& platen = sim.walls()[rig.axial_wall];
    platen.servo.active = false;
    platen.velocity = {0, 0, -0.005};
    sim.reset_ledger();
    const double height = *sim.geometry().extent[2];
    // The lateral stress is judged as the output rows report it: averaged over blocks of
    // 100 steps (the wall forces of a 512-particle sample fluctuate by ~1% step to step).
    double worst = 0.0;
    std::vector<double> block;
    int in_block = 0;
    StageBalance shear;
    while (*sim.geometry().extent[2] > 0.99 * height) {
        sim.step();
        shear.watch(sim.ledger());
        const auto lateral = lateral_stresses(sim, rig.axial_wall);
        block.resize(lateral.size(), 0.0);
        for (std::size_t k = 0; k < lateral.size(); ++k) block[k] += lateral[k];
        if (++in_block == 100) {
            for (double sum : block) worst = std::max(worst, std::abs(sum / 100 / target - 1.0));
            std::fill(block.begin(), block.end(), 0.0);
            in_block = 0;
        }
    }
    EXPECT_LT(worst, 0.01);
    EXPECT_GT(axial_stress(sim, rig.axial_wall), 1.1 * target);  // a deviator builds up
    EXPECT_GT(sim.ledger().E_friction, 0.01 * sim.ledger().W_boundary);  // the grains slid
    EXPECT_LT(shear.relative(sim.ledger()), 1e-6) << "axial compression";
    // Love-Weber agrees with the boundary forces on the mean lateral stress (within 2%).
    const auto& o = sim.observation();
    ASSERT_TRUE(o.has_stress);
    sim.step(true);
    EXPECT_NEAR(0.5 * (sim.observation().stress[0] + sim.observation().stress[4]) / target, 1.0, 0.02);
}

// Issue 3 test 1 for walls: a frictionless, undamped, elastic packing in the cube of six
// walls, compressed by the three servo walls from rest at p0 to 1.2 p0 and released back to
// p0: the walls' work returns to the change of stored plus kinetic energy within 1e-6 of its
// peak (no energy leaves an elastic system but through the walls), and the walls come back.
// The packing is jammed (lattice spacing 1.86 radii, as in periodic_cell_test.cpp) and
// settled at p0 = 5 MPa: a looser frictionless packing rearranges as the walls push it and,
// undamped, keeps the released energy as motion, which no longer is an elastic test.
TEST(ServoWalls, ElasticCubeCompressedAndReleasedBalancesTheWallsWork) {
    const double p0 = 5e6;
    Rig rig = cube(p0, lattice(1.86, 0.05));
    auto& sim = rig.sim;
    auto frictionless = sim.materials();
    frictionless[0].friction = 0.0;
    sim.set_materials(frictionless);
    sim.set_damping({.local_coefficient = 0.7});
    StageBalance unjudged;
    ASSERT_TRUE(consolidate(rig, p0, 1e-6, 80000, unjudged));
    sim.set_damping({});
    sim.reset_ledger();
    for (auto& w : sim.walls()) w.servo.max_speed = 0.004;
    const double start = sim.walls()[rig.axial_wall].point.z;
    double peak = 0.0, deepest = 0.0;
    auto run = [&](double target) {
        set_targets(sim, target);
        for (int k = 0; k < 15000; ++k) {
            sim.step();
            peak = std::max(peak, std::abs(sim.ledger().W_boundary));
            deepest = std::max(deepest, start - sim.walls()[rig.axial_wall].point.z);
        }
    };
    run(1.2 * p0);
    EXPECT_NEAR(axial_stress(sim, rig.axial_wall) / (1.2 * p0), 1.0, 0.01);
    run(p0);
    const auto& l = sim.ledger();
    EXPECT_GT(peak, 0.2 * l.initial_energy);  // a real compression
    EXPECT_EQ(l.E_friction, 0.0);
    EXPECT_EQ(l.E_damp_local, 0.0);  // none left over from the damped settling
    EXPECT_NEAR(l.W_boundary, l.stored() + l.kinetic() - l.initial_energy, 1e-6 * peak);
    EXPECT_LT(std::abs(l.W_boundary), 0.02 * peak);  // and it came back
    EXPECT_LT(std::abs(start - sim.walls()[rig.axial_wall].point.z), 0.02 * deepest);
}

TEST(ServoWalls, CubeHolds100kPa) { check_servo(cube(1e5), 1e5); }
TEST(ServoWalls, CubeHolds1MPa) { check_servo(cube(1e6), 1e6); }
TEST(ServoWalls, CylinderHolds100kPa) { check_servo(cylinder(1e5), 1e5); }
TEST(ServoWalls, CylinderHolds1MPa) { check_servo(cylinder(1e6), 1e6); }

// A state saved while the servos close in on the sample, with contact dashpots (whose sum
// is in the servo's gain, wall_motion.hpp), goes on bit for bit from where it was saved:
// the walls' sums the next servo update reads are part of the state.
TEST(ServoWalls, AStateSavedWithDashpotsGoesOnBitForBit) {
    auto damped = materials();
    for (auto& m : damped) m.restitution = 0.5;
    const auto sample = lattice();
    const auto make = [&](ParticleStore p) {
        return engine::Simulation(std::move(p), damped, contact::LawKind::hertz_mindlin,
                                  settings(sample.particles), std::nullopt, cube(1e5).sim.walls());
    };
    engine::Simulation sim = make(sample.particles);
    // Until a servo regulates (below its top speed, where the gain acts) with dashpots.
    const auto regulating = [&] {
        for (std::size_t w = 0; w < sim.walls().size(); ++w) {
            const auto& wall = sim.walls()[w];
            if (wall.servo.active && sim.plane_walls().damping[w] > 0.0 &&
                std::abs(wall.compression_speed()) < 0.5 * wall.servo.max_speed)
                return true;
        }
        return false;
    };
    int steps = 0;
    for (; steps < 40000 && !regulating(); ++steps) sim.step();
    ASSERT_TRUE(regulating()) << steps << " steps";
    std::stringstream saved;
    sim.save_state(saved);
    std::istringstream for_particles(saved.str()), for_state(saved.str());
    engine::Simulation restored =
        make(engine::Simulation::particles_of_state(for_particles, "saved", damped));
    restored.restore_state(for_state, "saved");
    for (int k = 0; k < 200; ++k) {
        sim.step();
        restored.step();
    }
    for (std::size_t w = 0; w < sim.walls().size(); ++w)
        EXPECT_EQ(sim.walls()[w].point, restored.walls()[w].point) << sim.walls()[w].name;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
        ASSERT_EQ(sim.particles().position[i], restored.particles().position[i]) << i;
}

}  // namespace
}  // namespace grainlab
