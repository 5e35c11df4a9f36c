// Property tests of the contact laws, each against a closed form or an exact identity:
//  - Hertz normal force against paper 002 eq 1 across overlaps 1e-9..1e-4 m (relative 1e-12),
//    its tangential stiffness against eq 3 (1e-12) and E_sn against eq 31 (1e-12);
//  - normal force = dE_sn/d(overlap) by central differences, for both laws (1e-6), in the law
//    and through the engine's force loops (force = -grad E with respect to a position);
//  - material mixing: identical materials reduce to the like-material formulas, unlike ones
//    follow the effective-modulus and series-stiffness rules (1e-14);
//  - tangential spring, both forms: |Ft| <= mu Fn after slip (1e-12), the energy split
//    dE_st + dE_f - dW_kt = -(F_old + F_new)/2 . d exact to round-off (1e-12 of the terms),
//    and friction dissipation >= 0 while sliding.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/contact/hertz_mindlin_law.hpp"
#include "grainlab/contact/linear_law.hpp"
#include "grainlab/contact/material.hpp"
#include "grainlab/contact/tangential_spring.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/engine/simulation.hpp"
#include "support/property_fixtures.hpp"

namespace grainlab::contact {
namespace {

using testing::Random;

Material quartz() {
    Material m;
    m.name = "quartz";
    m.shear_modulus = 29.17e9;  // paper 002 values
    m.poisson_ratio = 0.2;
    m.density = 2670.0;
    m.friction = 0.5;
    return m;
}

ContactKinematics at_rest(double overlap, double effective_radius, const Vec3& normal = {0, 0, 1}) {
    return {normal, overlap, effective_radius, 1e-5, {}, 1e-7};
}

std::vector<double> log_spaced(double lo, double hi, int count) {
    std::vector<double> out;
    for (int k = 0; k < count; ++k) out.push_back(lo * std::pow(hi / lo, double(k) / (count - 1)));
    return out;
}

// Paper 002 eq 1 and eq 3 written exactly as printed: rg = sqrt(ra rb / (ra + rb)).
double eq1_normal_force(double g, double nu, double ra, double rb, double overlap) {
    const double rg = std::sqrt(ra * rb / (ra + rb));
    return 4.0 * g * rg / (3.0 * (1.0 - nu)) * std::pow(overlap, 1.5);
}
double eq3_tangential_stiffness(double g, double nu, double ra, double rb, double overlap) {
    const double rg = std::sqrt(ra * rb / (ra + rb));
    return 4.0 * g * rg / (2.0 - nu) * std::sqrt(overlap);
}

// The tangential stiffness a law applies, read from one sticking increment from an empty
// history: F = -kt d exactly, with d a small purely tangential displacement.
template <class Law>
double measured_tangential_stiffness(const typename Law::PairParams& p, double overlap,
                                     double effective_radius, double expected_kt) {
    ContactHistory h{};
    ContactKinematics k = at_rest(overlap, effective_radius);
    const double fn = Law::evaluate(p, k, h).normal_force;
    // A displacement far below the slip limit, along x (normal along z, so no projection
    // round-off): kt d = 1e-3 mu Fn.
    const double d = 1e-3 * p.friction * fn / expected_kt;
    k.relative_velocity = {d / k.time_step, 0, 0};
    const ContactResponse r = Law::evaluate(p, k, h);
    EXPECT_FALSE(r.sliding);
    return norm(h.tangential_force) / (k.relative_velocity.x * k.time_step);
}

TEST(HertzMindlinLaw, NormalForceMatchesPaperEq1AcrossOverlaps) {
    struct Case {
        double g, nu, ra, rb;
    };
    const Case cases[] = {{29.17e9, 0.2, 1e-3, 1e-3},
                          {29.17e9, 0.2, 1e-3, 2e-2},  // size ratio 20
                          {70e9, 0.3, 5e-4, 1.5e-3},
                          {1e8, -0.5, 2e-3, 1e-4},  // auxetic: nu may be negative
                          {5e9, 0.49, 1e-2, 1e-2}};
    for (const Case& c : cases) {
        Material m = quartz();
        m.shear_modulus = c.g;
        m.poisson_ratio = c.nu;
        const auto p = HertzMindlinLaw::pair(m, m);
        const double rstar = c.ra * c.rb / (c.ra + c.rb);
        for (const double overlap : log_spaced(1e-9, 1e-4, 26)) {
            const double expected = eq1_normal_force(c.g, c.nu, c.ra, c.rb, overlap);
            ContactHistory h{};
            const ContactResponse r = HertzMindlinLaw::evaluate(p, at_rest(overlap, rstar), h);
            EXPECT_NEAR(r.normal_force / expected, 1.0, 1e-12) << overlap;
            EXPECT_NEAR(HertzMindlinLaw::normal_force(p, rstar, overlap) / expected, 1.0, 1e-12);
            // The force acts on i along -n (repulsion), with no tangential part at rest.
            EXPECT_NEAR(r.force_on_i.z / -expected, 1.0, 1e-12);
            EXPECT_EQ(r.force_on_i.x, 0.0);
            EXPECT_EQ(r.force_on_i.y, 0.0);
            // Eq 31: E_sn = 2/5 Fn alpha.
            EXPECT_NEAR(r.normal_strain_energy / (0.4 * expected * overlap), 1.0, 1e-12);
            EXPECT_EQ(r.friction_step, 0.0);
        }
    }
}

TEST(HertzMindlinLaw, TangentialStiffnessMatchesPaperEq3) {
    for (const double nu : {0.2, 0.0, 0.35}) {
        Material m = quartz();
        m.poisson_ratio = nu;
        const auto p = HertzMindlinLaw::pair(m, m);
        for (const double rb : {1e-3, 2e-2}) {
            const double ra = 1e-3, rstar = ra * rb / (ra + rb);
            for (const double overlap : log_spaced(1e-9, 1e-4, 11)) {
                const double expected =
                    eq3_tangential_stiffness(m.shear_modulus, nu, ra, rb, overlap);
                const double kt =
                    measured_tangential_stiffness<HertzMindlinLaw>(p, overlap, rstar, expected);
                EXPECT_NEAR(kt / expected, 1.0, 1e-12) << "nu " << nu << " overlap " << overlap;
            }
        }
    }
}

// Two separately built but identical materials give exactly the like-material parameters,
// and those reduce to eqs 1 and 3: E* = G / (1 - nu), G* = G / (2 (2 - nu)).
TEST(HertzMindlinLaw, MixingOfIdenticalMaterialsReducesToLikeMaterialFormula) {
    Material a = quartz(), b = quartz();
    b.name = "quartz copy";
    b.friction = 0.3;
    const auto like = HertzMindlinLaw::pair(a, a);
    const auto mixed = HertzMindlinLaw::pair(a, b);
    const double g = a.shear_modulus, nu = a.poisson_ratio;
    EXPECT_NEAR(mixed.effective_young / (g / (1.0 - nu)), 1.0, 1e-14);
    EXPECT_NEAR(mixed.effective_shear / (g / (2.0 * (2.0 - nu))), 1.0, 1e-14);
    EXPECT_EQ(mixed.effective_young, like.effective_young);
    EXPECT_EQ(mixed.effective_shear, like.effective_shear);
    EXPECT_EQ(mixed.friction, 0.3);  // the smaller coefficient governs
}

// Unlike materials: 1/E* = sum (1 - nu^2)/E, 1/G* = sum (2 - nu)/G, symmetric in the pair;
// Fn = 4/3 E* sqrt(R*) alpha^(3/2) and kt = 8 G* sqrt(R* alpha).
TEST(HertzMindlinLaw, UnlikeMaterialsUseEffectiveModuli) {
    Material a = quartz(), b = quartz();
    b.shear_modulus = 3e9;
    b.poisson_ratio = 0.35;
    const auto ab = HertzMindlinLaw::pair(a, b), ba = HertzMindlinLaw::pair(b, a);
    EXPECT_EQ(ab.effective_young, ba.effective_young);
    EXPECT_EQ(ab.effective_shear, ba.effective_shear);
    const double ea = 2 * a.shear_modulus * (1 + a.poisson_ratio);
    const double eb = 2 * b.shear_modulus * (1 + b.poisson_ratio);
    const double estar = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / ea +
                                (1 - b.poisson_ratio * b.poisson_ratio) / eb);
    const double gstar =
        1.0 / ((2 - a.poisson_ratio) / a.shear_modulus + (2 - b.poisson_ratio) / b.shear_modulus);
    EXPECT_NEAR(ab.effective_young / estar, 1.0, 1e-14);
    EXPECT_NEAR(ab.effective_shear / gstar, 1.0, 1e-14);
    const double rstar = 1e-3 * 3e-3 / 4e-3;
    for (const double overlap : log_spaced(1e-9, 1e-4, 11)) {
        ContactHistory h{};
        const double fn = HertzMindlinLaw::evaluate(ab, at_rest(overlap, rstar), h).normal_force;
        EXPECT_NEAR(fn / (4.0 / 3.0 * estar * std::sqrt(rstar) * std::pow(overlap, 1.5)), 1.0,
                    1e-12);
        const double kt_expected = 8.0 * gstar * std::sqrt(rstar * overlap);
        EXPECT_NEAR(
            measured_tangential_stiffness<HertzMindlinLaw>(ab, overlap, rstar, kt_expected) /
                kt_expected,
            1.0, 1e-12);
    }
}

// PFC convention: each body has a stiffness; the contact is the two springs in series.
TEST(LinearLaw, ContactStiffnessIsSeriesCombinationOfBodies) {
    Material a, b;
    a.normal_stiffness = 1e6;
    a.shear_stiffness = 4e5;
    b.normal_stiffness = 3e7;
    b.shear_stiffness = 2e6;
    const auto ab = LinearLaw::pair(a, b), ba = LinearLaw::pair(b, a);
    const double kn = 1.0 / (1.0 / a.normal_stiffness + 1.0 / b.normal_stiffness);
    const double ks = 1.0 / (1.0 / a.shear_stiffness + 1.0 / b.shear_stiffness);
    EXPECT_NEAR(ab.normal_stiffness / kn, 1.0, 1e-14);
    EXPECT_NEAR(ab.shear_stiffness / ks, 1.0, 1e-14);
    EXPECT_EQ(ab.normal_stiffness, ba.normal_stiffness);
    EXPECT_EQ(ab.shear_stiffness, ba.shear_stiffness);
    // Like bodies: half of one body's stiffness.
    EXPECT_NEAR(LinearLaw::pair(a, a).normal_stiffness / (0.5 * a.normal_stiffness), 1.0, 1e-15);
    for (const double overlap : log_spaced(1e-9, 1e-4, 11)) {
        ContactHistory h{};
        const ContactResponse r = LinearLaw::evaluate(ab, at_rest(overlap, 1e-3), h);
        EXPECT_NEAR(r.normal_force / (kn * overlap), 1.0, 1e-12);
        // E_sn = Fn^2 / (2 kn).
        EXPECT_NEAR(r.normal_strain_energy / (r.normal_force * r.normal_force / (2 * kn)), 1.0,
                    1e-12);
        EXPECT_NEAR(measured_tangential_stiffness<LinearLaw>(ab, overlap, 1e-3, ks) / ks, 1.0,
                    1e-12);
    }
}

// Fn = dE_sn/d(alpha) by central differences, step 1e-4 alpha: the truncation error is about
// (1e-4)^2 / 6 relative for alpha^(5/2), round-off about 1e-12, both well inside 1e-6.
template <class Law>
void expect_force_is_energy_derivative(const typename Law::PairParams& p, double rstar) {
    for (const double overlap : log_spaced(1e-9, 1e-4, 21)) {
        auto energy = [&](double a) {
            ContactHistory h{};
            return Law::evaluate(p, at_rest(a, rstar), h).normal_strain_energy;
        };
        ContactHistory h{};
        const double fn = Law::evaluate(p, at_rest(overlap, rstar), h).normal_force;
        const double step = 1e-4 * overlap;
        const double derivative = (energy(overlap + step) - energy(overlap - step)) / (2 * step);
        EXPECT_NEAR(derivative / fn, 1.0, 1e-6) << Law::name << " overlap " << overlap;
    }
}

TEST(ContactLaws, NormalForceIsDerivativeOfNormalStrainEnergy) {
    Material a = quartz(), b = quartz();
    b.shear_modulus = 3e9;
    b.poisson_ratio = 0.35;
    b.normal_stiffness = 4e6;
    for (const double rstar : {5e-4, 1e-3 * 2e-2 / 2.1e-2}) {
        expect_force_is_energy_derivative<HertzMindlinLaw>(HertzMindlinLaw::pair(a, a), rstar);
        expect_force_is_energy_derivative<HertzMindlinLaw>(HertzMindlinLaw::pair(a, b), rstar);
        expect_force_is_energy_derivative<LinearLaw>(LinearLaw::pair(a, a), rstar);
        expect_force_is_energy_derivative<LinearLaw>(LinearLaw::pair(a, b), rstar);
    }
}

// The same property through the engine, where the overlap comes from the positions: the
// force on each body of a resting two-sphere (or sphere-wall) Simulation is -grad E_sn with
// respect to that body's position, component by component (central differences, step 1e-4
// of the overlap; relative 1e-6 of |F|).
struct RestingForces {
    std::array<Vec3, 2> force;  // by particle id
    double strain_energy;
};

RestingForces resting_forces(LawKind law, const std::vector<Material>& materials,
                             const ParticleStore& p,
                             const std::vector<boundary::PlaneWall>& walls) {
    engine::SimulationSettings settings;
    settings.time_step = 1e-9;  // not used: nothing is advanced
    const engine::Simulation sim(p, materials, law, settings, std::nullopt, walls);
    RestingForces out{};
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
        out.force[sim.particles().id[i]] = sim.particles().force[i];
    out.strain_energy = sim.ledger().E_strain_n;
    return out;
}

void expect_engine_forces_are_energy_gradients(LawKind law) {
    Material a = quartz(), b = quartz();
    b.shear_modulus = 5e9;
    b.poisson_ratio = 0.3;
    b.normal_stiffness = 3e6;
    const std::vector<Material> materials{a, b};
    Random rng(31);
    for (int trial = 0; trial < 5; ++trial) {
        const double ri = 1e-3, rj = 1e-3 * (1.0 + 19.0 * rng.uniform());
        const double overlap = 1e-6 * std::pow(100.0, rng.uniform());
        const Vec3 n = rng.direction();
        const double step = 1e-4 * overlap;

        ParticleStore pair;
        pair.add_sphere({0, 0, 0}, ri, 2650.0, 0);
        pair.add_sphere(n * (ri + rj - overlap), rj, 2650.0, 1);
        const RestingForces at = resting_forces(law, materials, pair, {});
        ASSERT_GT(norm(at.force[0]), 0.0);
        EXPECT_NEAR(norm(at.force[0] + at.force[1]), 0.0, 1e-14 * norm(at.force[0]));
        for (int body = 0; body < 2; ++body)
            for (int axis = 0; axis < 3; ++axis) {
                ParticleStore plus = pair, minus = pair;
                plus.position[body][axis] += step;
                minus.position[body][axis] -= step;
                const double gradient = (resting_forces(law, materials, plus, {}).strain_energy -
                                         resting_forces(law, materials, minus, {}).strain_energy) /
                                        (2 * step);
                EXPECT_NEAR(-gradient, at.force[body][axis], 1e-6 * norm(at.force[0]))
                    << (law == LawKind::linear ? "linear" : "hertz") << " body " << body << " axis "
                    << axis;
            }

        // A particle against a plane wall of the other material.
        const std::vector<boundary::PlaneWall> walls{
            testing::plane_wall("wall", n * (ri - overlap), -n, {}, 1)};
        ParticleStore single;
        single.add_sphere({0, 0, 0}, ri, 2650.0, 0);
        const RestingForces on_wall = resting_forces(law, materials, single, walls);
        ASSERT_GT(norm(on_wall.force[0]), 0.0);
        for (int axis = 0; axis < 3; ++axis) {
            ParticleStore plus = single, minus = single;
            plus.position[0][axis] += step;
            minus.position[0][axis] -= step;
            const double gradient = (resting_forces(law, materials, plus, walls).strain_energy -
                                     resting_forces(law, materials, minus, walls).strain_energy) /
                                    (2 * step);
            EXPECT_NEAR(-gradient, on_wall.force[0][axis], 1e-6 * norm(on_wall.force[0]))
                << "wall axis " << axis;
        }
    }
}

TEST(ContactLaws, EngineForcesAreNegativeEnergyGradients) {
    expect_engine_forces_are_energy_gradients(LawKind::hertz_mindlin);
    expect_engine_forces_are_energy_gradients(LawKind::linear);
}

// ---------------------------------------------------------------------------------------
// Tangential spring.

struct SpringStep {
    ContactKinematics kinematics;
    ContactHistory before, after;
    ContactResponse response;
};

// A random contact history: the normal direction wanders, the overlap varies (with a floor
// so the contact stays closed) and the tangential velocity changes direction often, so that
// the contact alternates between sticking, sliding and reversing. `monotone_overlap` keeps
// the overlap non-decreasing (then mu Fn never shrinks).
template <class Law>
std::vector<SpringStep> random_spring_history(const typename Law::PairParams& p, int steps,
                                              bool monotone_overlap, std::uint64_t seed) {
    Random rng(seed);
    std::vector<SpringStep> out;
    ContactHistory h{};
    Vec3 n = rng.direction();
    double overlap = 2e-6;
    const double dt = 1e-7;
    for (int s = 0; s < steps; ++s) {
        n = n + rng.direction() * 0.05;
        n *= 1.0 / norm(n);
        overlap = monotone_overlap ? overlap * (1.0 + 0.02 * rng.uniform())
                                   : std::max(2e-7, overlap * (1.0 + 0.2 * rng.uniform(-1, 1)));
        // Displacements from 1e-3 to 3 overlaps per step: the slip displacement mu Fn / kt
        // is of the order of the overlap for both laws, so this spans sticking to sliding.
        const double speed = overlap / dt * std::pow(10.0, rng.uniform(-3.0, 0.5));
        const Vec3 v = rng.direction() * speed;
        SpringStep step{{n, overlap, 7e-4, 2e-5, v, dt}, h, {}, {}};
        step.response = Law::evaluate(p, step.kinematics, h);
        step.after = h;
        out.push_back(step);
    }
    return out;
}

template <class Law>
void expect_coulomb_limit_and_exact_split(const typename Law::PairParams& p, bool monotone,
                                          bool damped) {
    const auto history = random_spring_history<Law>(p, 400, monotone, 41);
    std::size_t sliding = 0, sticking = 0;
    for (const SpringStep& s : history) {
        const ContactKinematics& k = s.kinematics;
        const ContactResponse& r = s.response;
        const double limit = p.friction * r.normal_force;
        // Coulomb: the applied tangential force (spring plus dashpot) is within mu Fn. The
        // stored spring alone is too when there is no dashpot; with one, a sticking spring
        // may exceed mu Fn while the dashpot pulls the total back inside the limit.
        const Vec3 applied = r.force_on_i - k.normal * dot(r.force_on_i, k.normal);
        EXPECT_LE(norm(applied), limit * (1 + 1e-12));
        if (!damped || r.sliding) {
            EXPECT_LE(norm(s.after.tangential_force), limit * (1 + 1e-12));
        }
        if (r.sliding) {
            ++sliding;
            if (limit > 0.0) {
                EXPECT_NEAR(norm(s.after.tangential_force) / limit, 1.0, 1e-12);
            } else {
                EXPECT_EQ(norm(s.after.tangential_force), 0.0);
            }
        } else {
            ++sticking;
            EXPECT_EQ(r.friction_step, 0.0);
        }
        // The energy split: with F_old the spring rotated into the current plane,
        // dE_st + dE_f - dW_kt = -(F_old + F_new)/2 . d exactly (to round-off of the terms);
        // dW_kt is zero in the incremental form.
        const Vec3 old_spring = rotate_into_plane(s.before.tangential_force, k.normal);
        const Vec3 v_t = k.relative_velocity - k.normal * dot(k.relative_velocity, k.normal);
        const Vec3 d = v_t * k.time_step;
        const Vec3 mean = (old_spring + s.after.tangential_force) * 0.5;
        const double received = -dot(mean, d);
        const double scale = std::abs(r.tangential_energy_step) + std::abs(r.friction_step) +
                             std::abs(r.stiffness_work) + norm(mean) * norm(d) +
                             std::abs(s.before.tangential_strain_energy);
        EXPECT_NEAR(r.tangential_energy_step + r.friction_step - r.stiffness_work, received,
                    1e-12 * scale);
        if constexpr (Law::tangential_form == TangentialForm::incremental) {
            // The history accumulates exactly the returned increments.
            EXPECT_EQ(s.after.tangential_strain_energy,
                      s.before.tangential_strain_energy + r.tangential_energy_step);
            EXPECT_EQ(r.stiffness_work, 0.0);
        } else {
            // The total form keeps the closed form E_st = |Ft|^2 / (2 kt).
            const double kt = 8.0 * p.effective_shear * std::sqrt(k.effective_radius * k.overlap);
            EXPECT_NEAR(s.after.tangential_strain_energy,
                        norm2(s.after.tangential_force) / (2.0 * kt),
                        1e-13 * s.after.tangential_strain_energy);
            EXPECT_NEAR(s.after.tangential_strain_energy,
                        s.before.tangential_strain_energy + r.tangential_energy_step, 1e-12 * scale);
        }
        // Rotation into the new plane keeps the magnitude and removes the normal part.
        EXPECT_NEAR(norm(old_spring), norm(s.before.tangential_force),
                    1e-14 * norm(s.before.tangential_force));
        EXPECT_LE(std::abs(dot(old_spring, k.normal)), 1e-14 * norm(old_spring) + 1e-300);
    }
    EXPECT_GT(sliding, 40u);
    EXPECT_GT(sticking, 40u);
}

TEST(TangentialSpring, CoulombLimitAndExactEnergySplit) {
    for (const double restitution : {1.0, 0.5}) {
        Material m = quartz();
        m.restitution = restitution;  // < 1 adds contact dashpots in both directions
        const bool damped = restitution < 1.0;
        const auto hertz = HertzMindlinLaw::pair(m, m);
        expect_coulomb_limit_and_exact_split<HertzMindlinLaw>(hertz, false, damped);
        expect_coulomb_limit_and_exact_split<HertzMindlinLaw>(hertz, true, damped);
        expect_coulomb_limit_and_exact_split<HertzMindlinTotalLaw>(hertz, false, damped);
        expect_coulomb_limit_and_exact_split<HertzMindlinTotalLaw>(hertz, true, damped);
        m.normal_stiffness = 2e6;
        m.shear_stiffness = 1.5e6;
        const auto linear = LinearLaw::pair(m, m);
        expect_coulomb_limit_and_exact_split<LinearLaw>(linear, false, damped);
        expect_coulomb_limit_and_exact_split<LinearLaw>(linear, true, damped);
    }
}

// With a constant stiffness the signed eq 33 telescopes: E_st = |Ft|^2 / (2 ks) at every step,
// however the contact slid or turned (rotation into the plane keeps |Ft|). Relative 1e-9
// after 400 steps of accumulated round-off.
TEST(TangentialSpring, LinearStrainEnergyMatchesSpringState) {
    Material m;
    m.friction = 0.4;
    m.shear_stiffness = 1.5e6;
    const auto p = LinearLaw::pair(m, m);
    double largest = 0.0;
    for (const SpringStep& s : random_spring_history<LinearLaw>(p, 400, false, 42))
        largest = std::max(largest, s.after.tangential_strain_energy);
    for (const SpringStep& s : random_spring_history<LinearLaw>(p, 400, false, 42)) {
        const double closed_form = norm2(s.after.tangential_force) / (2.0 * p.shear_stiffness);
        EXPECT_NEAR(s.after.tangential_strain_energy, closed_form, 1e-9 * largest);
    }
}

// Sliding dissipates: with |F_old| <= mu Fn_new (normal force constant or growing) and no
// dashpot, dE_f = (1 - mu Fn/|F_trial|)(F_trial . F_old + mu Fn |F_trial|) / (2 kt) >= 0,
// reversals included. Allowed round-off: 1e-12 of (mu Fn)^2 / kt.
template <class Law>
void expect_sliding_dissipates(const typename Law::PairParams& p, double stiffness_scale) {
    const auto history = random_spring_history<Law>(p, 400, true, 43);
    std::size_t sliding = 0;
    double total = 0.0;
    for (const SpringStep& s : history) {
        if (!s.response.sliding) continue;
        ++sliding;
        const double limit = p.friction * s.response.normal_force;
        EXPECT_GE(s.response.friction_step, -1e-12 * limit * limit / stiffness_scale);
        total += s.response.friction_step;
    }
    EXPECT_GT(sliding, 40u);
    EXPECT_GT(total, 0.0);
}

TEST(TangentialSpring, FrictionDissipationIsNonNegativeWhileSliding) {
    Material m = quartz();
    const auto hertz = HertzMindlinLaw::pair(m, m);
    // kt at the smallest overlap of the history bounds the scale (mu Fn)^2 / kt from above.
    expect_sliding_dissipates<HertzMindlinLaw>(hertz,
                                               8 * hertz.effective_shear * std::sqrt(7e-4 * 2e-6));
    expect_sliding_dissipates<HertzMindlinTotalLaw>(
        hertz, 8 * hertz.effective_shear * std::sqrt(7e-4 * 2e-6));
    m.shear_stiffness = 1.5e6;
    const auto linear = LinearLaw::pair(m, m);
    expect_sliding_dissipates<LinearLaw>(linear, linear.shear_stiffness);
}

// With a tangential dashpot, slip is decided on the spring alone: a displacement that loads
// the spring to half the slip limit sticks, the spring holds exactly what the displacement
// gave it (kt d), the dashpot is scaled so the applied force stays within mu Fn, and no
// friction is booked (it would otherwise be negative: energy the displacement never gave).
TEST(TangentialSpring, FrictionDissipationIsNonNegativeWhileSlidingWithDashpot) {
    Material m = quartz();
    m.restitution = 0.5;
    const auto p = HertzMindlinLaw::pair(m, m);
    const double overlap = 1e-6, rstar = 5e-4, dt = 1e-8;
    ContactHistory h{};
    ContactKinematics k{{0, 0, 1}, overlap, rstar, 1e-5, {}, dt};
    const double fn = HertzMindlinLaw::evaluate(p, k, h).normal_force;
    const double kt = 8.0 * p.effective_shear * std::sqrt(rstar * overlap);
    // A tangential displacement that alone would load the spring to half the slip limit.
    k.relative_velocity = {0.5 * p.friction * fn / (kt * dt), 0, 0};
    const ContactResponse r = HertzMindlinLaw::evaluate(p, k, h);
    EXPECT_FALSE(r.sliding);
    EXPECT_EQ(r.friction_step, 0.0);
    const double limit = p.friction * r.normal_force;
    EXPECT_NEAR(norm(h.tangential_force) / (0.5 * p.friction * fn), 1.0, 1e-12);
    const Vec3 tangential = r.force_on_i + k.normal * r.normal_force;
    EXPECT_LE(norm(tangential), limit * (1.0 + 1e-12));
    EXPECT_GT(norm(r.dashpot_on_i), 0.0);
    // Far beyond the limit the spring slips and friction is positive.
    k.relative_velocity = {4.0 * p.friction * fn / (kt * dt), 0, 0};
    ContactHistory fresh{};
    const ContactResponse slip = HertzMindlinLaw::evaluate(p, k, fresh);
    EXPECT_TRUE(slip.sliding);
    EXPECT_GT(slip.friction_step, 0.0);
}

}  // namespace
}  // namespace grainlab::contact
