// The two tangential spring forms (contact/tangential_spring.hpp) on the case where they part
// analytically: two Hertz spheres given a tangential offset xi0, then pressed together with no
// further tangential motion, the overlap growing from a0 to 4 a0.
//  - incremental: no displacement, no increment: Ft stays kt(a0) xi0 and E_st stays
//    kt(a0) xi0^2 / 2, and no W_kt is booked;
//  - total: Ft = kt(a) xi0 = 2 kt(a0) xi0 at 4 a0 (kt ~ sqrt(a), paper 002 eq 3),
//    E_st = kt(a) xi0^2 / 2, and the energy the stiffening put in, W_kt = E_st(4 a0) - E_st(a0),
//    is booked step by step (relative 1e-12).
// A Coulomb limit reached while the overlap shrinks rescales the total form's displacement:
// |Ft| = mu Fn and the spring holds xi = mu Fn / kt.
#include <gtest/gtest.h>

#include <cmath>

#include "grainlab/contact/hertz_mindlin_law.hpp"
#include "grainlab/contact/material.hpp"

namespace grainlab::contact {
namespace {

Material glass(double friction) {
    Material m;
    m.name = "glass";
    m.shear_modulus = 29e9;
    m.poisson_ratio = 0.2;
    m.density = 2650.0;
    m.friction = friction;
    return m;
}

constexpr double effective_radius = 0.5e-3, effective_mass = 1e-5, dt = 1e-7;
constexpr double a0 = 1e-6;  // m
constexpr double offset = 2e-8;  // m, tangential offset given in one step

double kt(const HertzMindlinLaw::PairParams& p, double overlap) {
    return 8.0 * p.effective_shear * std::sqrt(effective_radius * overlap);  // eq 3
}

struct Pressing {
    ContactHistory history{};
    double stiffness_work = 0.0;  // J, summed over the steps
    double friction = 0.0;        // J
    bool slid = false;
};

// The offset in one step along x at overlap a0, then `steps` steps of pure normal approach to
// 4 a0 (the normal velocity is not used by the spring; the overlap is set each step).
template <class Law>
Pressing press(const typename Law::PairParams& p, int steps) {
    Pressing out;
    const Vec3 normal{0, 0, 1};
    const ContactKinematics shift{normal, a0, effective_radius, effective_mass,
                                  {-offset / dt, 0, 0}, dt};  // v_i - v_j: i moves by -xi0
    Law::evaluate(p, shift, out.history);
    for (int s = 1; s <= steps; ++s) {
        const double overlap = a0 * (1.0 + 3.0 * s / steps);
        const ContactKinematics k{normal, overlap, effective_radius, effective_mass, {}, dt};
        const ContactResponse r = Law::evaluate(p, k, out.history);
        out.stiffness_work += r.stiffness_work;
        out.friction += r.friction_step;
        out.slid = out.slid || r.sliding;
    }
    return out;
}

TEST(TangentialForms, IncrementalSpringKeepsItsForceWhileTheOverlapGrows) {
    const auto p = HertzMindlinLaw::pair(glass(0.5), glass(0.5));
    const Pressing r = press<HertzMindlinLaw>(p, 200);
    const double f0 = kt(p, a0) * offset;
    EXPECT_FALSE(r.slid);
    EXPECT_NEAR(r.history.tangential_force.x, f0, 1e-12 * f0);  // on i, against its motion
    EXPECT_EQ(r.history.tangential_force.y, 0.0);
    EXPECT_NEAR(r.history.tangential_strain_energy, 0.5 * kt(p, a0) * offset * offset,
                1e-12 * kt(p, a0) * offset * offset);
    EXPECT_EQ(r.stiffness_work, 0.0);
}

TEST(TangentialForms, TotalSpringFollowsTheStiffnessAndBooksItsWork) {
    const auto p = HertzMindlinTotalLaw::pair(glass(0.5), glass(0.5));
    const Pressing r = press<HertzMindlinTotalLaw>(p, 200);
    const double f1 = kt(p, 4 * a0) * offset;  // = 2 kt(a0) xi0
    EXPECT_NEAR(f1, 2.0 * kt(p, a0) * offset, 1e-12 * f1);
    EXPECT_FALSE(r.slid);
    EXPECT_NEAR(r.history.tangential_force.x, f1, 1e-12 * f1);
    const double e0 = 0.5 * kt(p, a0) * offset * offset, e1 = 0.5 * kt(p, 4 * a0) * offset * offset;
    EXPECT_NEAR(r.history.tangential_strain_energy, e1, 1e-12 * e1);
    EXPECT_NEAR(r.stiffness_work, e1 - e0, 1e-12 * e1);
    EXPECT_EQ(r.friction, 0.0);
}

TEST(TangentialForms, TotalSpringRescaledAtTheCoulombLimit) {
    // At a constant xi0 the ratio kt xi0 / (mu Fn) goes as 1/a (kt ~ a^0.5, Fn ~ a^1.5): set
    // at 1/2 at 4 a0, it reaches 1 at 2 a0 while the spheres separate to a0, and the spring
    // slides from there on.
    const auto params = HertzMindlinTotalLaw::pair(glass(1.0), glass(1.0));
    const double fn4 = HertzMindlinTotalLaw::normal_force(params, effective_radius, 4 * a0);
    const double mu = 2.0 * kt(params, 4 * a0) * offset / fn4;  // |Ft| = mu Fn / 2 at 4 a0
    const auto p = HertzMindlinTotalLaw::pair(glass(mu), glass(mu));
    ContactHistory h{};
    const Vec3 normal{0, 0, 1};
    HertzMindlinTotalLaw::evaluate(
        p, {normal, 4 * a0, effective_radius, effective_mass, {-offset / dt, 0, 0}, dt}, h);
    ASSERT_NEAR(h.tangential_force.x, kt(p, 4 * a0) * offset, 1e-12 * h.tangential_force.x);
    double friction = 0.0;
    for (int s = 1; s <= 300; ++s) {
        const double overlap = a0 * (4.0 - 3.0 * s / 300.0);
        friction += HertzMindlinTotalLaw::evaluate(
                        p, {normal, overlap, effective_radius, effective_mass, {}, dt}, h)
                        .friction_step;
    }
    const double fn1 = HertzMindlinTotalLaw::normal_force(p, effective_radius, a0);
    EXPECT_NEAR(h.tangential_force.x, mu * fn1, 1e-12 * mu * fn1);  // at the limit
    // The spring holds xi = mu Fn / kt, so E_st is (mu Fn)^2 / (2 kt).
    const double e1 = mu * fn1 * mu * fn1 / (2.0 * kt(p, a0));
    EXPECT_NEAR(h.tangential_strain_energy, e1, 1e-12 * e1);
    EXPECT_GT(friction, 0.0);
}

}  // namespace
}  // namespace grainlab::contact
