// The plane's Hertz law (contact/plane_hertz_law.hpp) against the line contact of two
// cylinders written out here from Johnson (1985): the approach of the axes under a load F
// per unit length, alpha(F) = sum_k F (1 - nu_k^2) / (pi E_k) (2 ln(4 R_k / a) - 1),
// a^2 = 4 F R* / (pi E*). The law inverts it; its stored energy is the integral of F against
// alpha, here by quadrature; its stiffness is the derivative, here by differences.
#include "grainlab/contact/plane_hertz_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace grainlab::contact {
namespace {

Material material(double shear_modulus, double poisson_ratio) {
    Material m;
    m.shear_modulus = shear_modulus;
    m.poisson_ratio = poisson_ratio;
    m.friction = 0.5;
    return m;
}

double compliance(const Material& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus();
}

// Johnson's approach for a load F; a wall (rigid or not) has rj = ri and is flat in R*.
double approach(double force, double ri, double rj, const Material& i, const Material& j,
                bool wall = false) {
    const double estar = 1.0 / (compliance(i) + compliance(j));
    const double rstar = wall ? ri : ri * rj / (ri + rj);
    const double a = std::sqrt(4.0 * force * rstar / (std::numbers::pi * estar));
    return force / std::numbers::pi *
           (compliance(i) * (2.0 * std::log(4.0 * ri / a) - 1.0) +
            compliance(j) * (2.0 * std::log(4.0 * rj / a) - 1.0));
}

ContactResponse evaluate(double overlap, double ri, double rj, const Material& i, const Material& j,
                         bool wall = false) {
    const double rstar = wall ? ri : ri * rj / (ri + rj);
    const ContactKinematics k{{1, 0, 0}, overlap, rstar, 1e-3, {}, 0.0, {}, ri, wall ? ri : rj};
    ContactHistory h{};
    return PlaneHertzLaw::evaluate(PlaneHertzLaw::pair(i, j), k, h);
}

TEST(PlaneHertzLaw, InvertsTheApproachOfTwoCylinders) {
    const Material sand = material(3e8, 0.25), glass = material(2.8e10, 0.22);
    for (double force : {1e-2, 1.0, 1e2, 1e4}) {             // N/m
        for (double rj : {1e-3, 2.5e-3}) {                   // like and unlike radii
            for (const Material* other : {&sand, &glass}) {  // like and unlike materials
                const double alpha = approach(force, 1e-3, rj, sand, *other);
                const ContactResponse r = evaluate(alpha, 1e-3, rj, sand, *other);
                EXPECT_NEAR(r.normal_force / force, 1.0, 1e-12) << force << " N/m, rj " << rj;
            }
        }
    }
}

TEST(PlaneHertzLaw, AgainstAWallTheDiscsOwnCompressionCounts) {
    // A rigid wall (its compliance 1e-9 of the disc's): alpha = F (1 - nu^2) / (pi E)
    // (2 ln(4 R / a) - 1), the disc's compression alone.
    const Material disc = material(3e8, 0.25), rigid = material(3e17, 0.25);
    const double force = 50.0, r = 1.5e-3;
    const double a = std::sqrt(4.0 * force * r * compliance(disc) / std::numbers::pi);
    const double alpha =
        force * compliance(disc) / std::numbers::pi * (2.0 * std::log(4.0 * r / a) - 1.0);
    EXPECT_NEAR(evaluate(alpha, r, r, disc, rigid, true).normal_force / force, 1.0, 1e-8);
    // A wall of the disc's material: its compression counted over the disc's radius.
    const double like = approach(force, r, r, disc, disc, true);
    EXPECT_NEAR(evaluate(like, r, r, disc, disc, true).normal_force / force, 1.0, 1e-12);
}

TEST(PlaneHertzLaw, NoOverlapNoForceAndBeyondItsRangeNoStiffness) {
    const Material sand = material(3e8, 0.25);
    const ContactResponse touching = evaluate(0.0, 1e-3, 1e-3, sand, sand);
    EXPECT_EQ(touching.normal_force, 0.0);
    EXPECT_EQ(touching.normal_strain_energy, 0.0);
    // Beyond alpha_max (about 1.08 R for like discs) the force stays that of s_max.
    const ContactResponse deep = evaluate(1.5e-3, 1e-3, 1e-3, sand, sand);
    EXPECT_GT(deep.normal_force, 0.0);
    EXPECT_EQ(deep.normal_stiffness, 0.0);
    EXPECT_EQ(evaluate(2e-3, 1e-3, 1e-3, sand, sand).normal_force, deep.normal_force);
}

TEST(PlaneHertzLaw, StoresTheWorkOfItsForceAndStiffensSlowly) {
    const Material sand = material(3e8, 0.25);
    const double ri = 1e-3, rj = 2e-3;
    const double alpha = approach(200.0, ri, rj, sand, sand);
    // Simpson's rule on 2000 intervals of F(alpha); the force's sqrt-like start (F ~ alpha /
    // ln(1/alpha)) is integrable, and the rule's error is below 1e-7 of the energy here.
    const int n = 2000;
    double work = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double weight = k == 0 || k == n ? 1.0 : k % 2 ? 4.0 : 2.0;
        work += weight * evaluate(alpha * k / n, ri, rj, sand, sand).normal_force;
    }
    work *= alpha / n / 3.0;
    const ContactResponse r = evaluate(alpha, ri, rj, sand, sand);
    EXPECT_NEAR(r.normal_strain_energy / work, 1.0, 1e-7);
    // Below the linear spring's 1/2 F alpha: the law stiffens.
    EXPECT_LT(r.normal_strain_energy, 0.5 * r.normal_force * alpha);
    // The tangent stiffness is dF/dalpha (central differences, 1e-6 of alpha).
    const double h = 1e-6 * alpha;
    const double slope = (evaluate(alpha + h, ri, rj, sand, sand).normal_force -
                          evaluate(alpha - h, ri, rj, sand, sand).normal_force) /
                         (2.0 * h);
    EXPECT_NEAR(r.normal_stiffness / slope, 1.0, 1e-6);
    // Nearly linear: a hundredfold load raises the stiffness by a fifth or so, not tenfold as
    // the sphere's F ~ alpha^(3/2) would (sqrt(100)).
    const double stiff_low =
        evaluate(approach(2.0, ri, rj, sand, sand), ri, rj, sand, sand).normal_stiffness;
    EXPECT_GT(r.normal_stiffness / stiff_low, 1.05);
    EXPECT_LT(r.normal_stiffness / stiff_low, 1.5);
}

}  // namespace
}  // namespace grainlab::contact
