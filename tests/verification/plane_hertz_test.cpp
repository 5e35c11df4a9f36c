// Hertz's law of discs in the plane ([simulation] dimension = 2, law = "hertz_mindlin": the
// line contact of cylinders, contact/plane_hertz_law.hpp) in the engine: a head-on collision
// of two discs follows the one-body equation m* alpha'' = -F(alpha) (integrated here by RK4)
// in its duration and greatest overlap and rebounds at its approach speed with a closed
// ledger; a disc at rest on a floor of its material presses into it as Johnson's line
// contact says for F = m g; and what the law does not have yet is refused naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "grainlab/contact/plane_hertz_law.hpp"
#include "grainlab/engine/simulation.hpp"
#include "support/scenario_text.hpp"
#include "support/scratch_dir.hpp"

namespace grainlab {
namespace {

using contact::LawKind;
using contact::Material;

Material sand() {
    Material m;
    m.density = 2650.0;  // over the unit thickness: kg/m2
    m.shear_modulus = 1e8;
    m.poisson_ratio = 0.25;
    m.friction = 0.0;
    return m;
}

// The law's force and energy for two like discs of radius r (a wall: flat, rj = ri).
contact::ContactResponse law_at(double overlap, double r, bool wall) {
    const double rstar = wall ? r : 0.5 * r;
    const contact::ContactKinematics k{{1, 0, 0}, overlap, rstar, 1.0, {}, 0.0, {}, r, r};
    contact::ContactHistory h{};
    return contact::PlaneHertzLaw::evaluate(contact::PlaneHertzLaw::pair(sand(), sand()), k, h);
}

struct Collision {
    double duration = 0.0, max_overlap = 0.0;
};

// m* alpha'' = -F(alpha) from alpha = 0 at speed v, by RK4 with `steps` steps per estimate.
Collision one_body_collision(double mstar, double r, double v, double dt) {
    double alpha = 0.0, rate = v, t = 0.0;
    Collision c;
    const auto accel = [&](double a) {
        return a > 0 ? -law_at(a, r, false).normal_force / mstar : 0.0;
    };
    while (alpha >= 0.0) {
        const double k1a = rate, k1v = accel(alpha);
        const double k2a = rate + 0.5 * dt * k1v, k2v = accel(alpha + 0.5 * dt * k1a);
        const double k3a = rate + 0.5 * dt * k2v, k3v = accel(alpha + 0.5 * dt * k2a);
        const double k4a = rate + dt * k3v, k4v = accel(alpha + dt * k3a);
        const double next = alpha + dt / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a);
        rate += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (next < 0.0) {  // the crossing, linearly within the step
            t += dt * alpha / (alpha - next);
            break;
        }
        alpha = next;
        t += dt;
        c.max_overlap = std::max(c.max_overlap, alpha);
    }
    c.duration = t;
    return c;
}

// The rebound speed over the approach speed of two discs of restitution `e` colliding
// head-on at 0.5 m/s, 400 steps a collision.
double measured_restitution(double e) {
    Material m = sand();
    m.restitution = e;
    const double r = 1e-3, v = 0.5;
    ParticleStore p;
    p.add_sphere({-r, 0, 0}, r, m.density, 0, {0.5 * v, 0, 0});
    p.add_sphere({r, 0, 0}, r, m.density, 0, {-0.5 * v, 0, 0});
    engine::SimulationSettings s;
    s.dimension = 2;
    const double mstar = 0.5 * m.density * std::numbers::pi * r * r;
    s.time_step = one_body_collision(mstar, r, v, 1e-9).duration / 400.0;
    engine::Simulation sim(p, {m}, LawKind::hertz_mindlin, s);
    for (int k = 0; k < 2000; ++k) sim.step();
    const auto& q = sim.particles();
    return norm(q.velocity[1] - q.velocity[0]) / v;
}

TEST(PlaneHertz, HeadOnCollisionOfTwoDiscs) {
    const Material m = sand();
    const double r = 1e-3, v = 0.5;  // approach speed
    ParticleStore p;
    p.add_sphere({-r, 0, 0}, r, m.density, 0, {0.5 * v, 0, 0});
    p.add_sphere({r, 0, 0}, r, m.density, 0, {-0.5 * v, 0, 0});
    engine::SimulationSettings s;
    s.dimension = 2;
    const double mass = m.density * std::numbers::pi * r * r, mstar = 0.5 * mass;
    // About 1/400 of the collision, as the sphere's impact test.
    const Collision reference = one_body_collision(mstar, r, v, 1e-9);
    s.time_step = reference.duration / 400.0;
    engine::Simulation sim(p, {m}, LawKind::hertz_mindlin, s);
    bool touching = false;
    double start = 0.0, max_overlap = 0.0, duration = 0.0, worst = 0.0;
    while (sim.time() < 5 * reference.duration) {
        sim.step();
        const auto& q = sim.particles();
        const double gap = norm(q.position[1] - q.position[0]) - 2 * r;
        if (gap < 0 && !touching) {
            touching = true;
            start = sim.time();
        }
        if (touching) max_overlap = std::max(max_overlap, -gap);
        if (touching && gap >= 0 && duration == 0.0) duration = sim.time() - start;
        worst = std::max(worst, std::abs(sim.ledger().error()) / sim.ledger().largest_term());
    }
    ASSERT_GT(duration, 0.0);
    // Within the steps' resolution of the crossings (1/400 each end).
    EXPECT_NEAR(duration / reference.duration, 1.0, 0.006);
    EXPECT_NEAR(max_overlap / reference.max_overlap, 1.0, 2e-5);
    const auto& q = sim.particles();
    EXPECT_NEAR(norm(q.velocity[1] - q.velocity[0]) / v, 1.0, 1e-6);
    // The stored energy returns as kinetic energy; the ledger follows it within the collision
    // to the onset's (omega dt)^2 (docs/theory/energy-ledger.md).
    EXPECT_LT(worst, 3e-5);
}

// The dashpots are the linear spring's for the asked restitution (plane_hertz_law.hpp): on
// this nearly linear law the rebound comes within 0.01 of it (measured 0.293, 0.492 and 0.795
// for 0.3, 0.5 and 0.8: a little below, as the contact stiffens while it is closed).
TEST(PlaneHertz, TheRestitutionIsNearlyTheLinearSprings) {
    for (double e : {0.3, 0.5, 0.8}) EXPECT_NEAR(measured_restitution(e), e, 0.015) << e;
}

TEST(PlaneHertz, ADiscAtRestOnAFloorPressesAsTheLineContactSays) {
    Material m = sand();
    const double r = 2e-3, g = 9.81;
    ParticleStore p;
    p.add_sphere({0, r, 0}, r, m.density, 0);
    engine::SimulationSettings s;
    s.dimension = 2;
    s.gravity = {0, -g, 0};
    s.damping.viscous_rate = 2000.0;  // to rest within the run
    s.time_step = 2e-6;
    engine::Simulation sim(p, {m}, LawKind::hertz_mindlin, s, std::nullopt,
                           {boundary::PlaneWall("floor", {0, 0, 0}, {0, 1, 0})});
    for (int k = 0; k < 20000; ++k) sim.step();
    const double weight = m.density * std::numbers::pi * r * r * g;  // N over the unit thickness
    // Johnson: alpha = F (1 - nu^2) / (pi E) (2 ln(4 r / a) - 1) for the disc and for the floor
    // (its compression counted over the disc's radius), a^2 = 4 F r / (pi E*).
    const double compliance = (1.0 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus();
    const double a = std::sqrt(4.0 * weight * r * 2.0 * compliance / std::numbers::pi);
    const double expected =
        2.0 * weight * compliance / std::numbers::pi * (2.0 * std::log(4.0 * r / a) - 1.0);
    const double overlap = r - sim.particles().position[0].y;
    EXPECT_NEAR(overlap / expected, 1.0, 1e-9);
    EXPECT_NEAR(law_at(overlap, r, true).normal_force / weight, 1.0, 1e-6);
}

class PlaneHertzInput : public testing::ScratchDirTest {};

TEST_F(PlaneHertzInput, WhatTheLawHasNotAreRefusedNamingTheKey) {
    const std::string head = R"([simulation]
dimension = 2
law = "hertz_mindlin"
gravity = [0, "-9.81 m/s2", 0]
[[materials]]
name = "grain"
density = "2650 kg/m3"
shear_modulus = "100 MPa"
poisson_ratio = 0.25
friction = 0.5
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
material = "grain"
[sample]
csv = "discs.csv"
[[stages]]
name = "settle"
steps = 200
output_interval = 100
)";
    write("discs.csv", "x,y,z,r\n0.001,0.0011,0,0.001\n0.0035,0.0011,0,0.001\n");
    write("ok.toml", head);
    write("ellipses.csv", "x,y,z,r,b\n0.001,0.0011,0,0.001,0.0008\n");
    struct Case {
        std::string file, text, expected;
    };
    const auto with = [&](const std::string& from, const std::string& to) {
        std::string text = head;
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    const std::vector<Case> cases{
        {"onset.toml", with("dimension = 2\n", "dimension = 2\ncontact_onset = \"balanced\"\n"),
         "simulation.contact_onset: expected \"law\" with law = \"hertz_mindlin\" in 2D"},
        {"total.toml", with("dimension = 2\n", "dimension = 2\ntangential = \"total\"\n"),
         "simulation.tangential: expected \"incremental\" with law = \"hertz_mindlin\" in 2D"},
        {"grow.toml", head + "grow = { factor = 1.01, rate = \"1 /s\" }\n",
         "stages[0].grow: expected no growth with law = \"hertz_mindlin\" in 2D"},
        {"ellipse.toml", with("discs.csv", "ellipses.csv"),
         "ellipses (the sample's column b) take the linear law"},
    };
    const auto run = [&](const std::string& file) {
        return grainlab::testing::run_grainlab(dir_, "run --no-report " + file + " -o out-" + file,
                                               "log.txt");
    };
    ASSERT_EQ(run("ok.toml"), 0) << slurp(dir_ / "log.txt");
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        write(c.file, c.text);
        EXPECT_EQ(run(c.file), 2);
        EXPECT_NE(slurp(dir_ / "log.txt").find(c.expected), std::string::npos)
            << slurp(dir_ / "log.txt");
    }
}

}  // namespace
}  // namespace grainlab
