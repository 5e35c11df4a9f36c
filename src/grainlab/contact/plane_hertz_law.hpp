#pragma once
// Hertz's contact of discs in the plane: the line contact of two parallel cylinders under a
// load F per unit length (plane strain; Johnson 1985, Contact Mechanics, chapters 4 and 5;
// Puttock and Thwaite 1969). The contact's half-width and the approach of the two axes are
//
//     a^2 = 4 F R* / (pi E*),
//     alpha = sum_k F (1 - nu_k^2) / (pi E_k) (2 ln(4 R_k / a) - 1),   k = i, j,
//
// with 1/E* = sum_k (1 - nu_k^2)/E_k, R* = R_i R_j / (R_i + R_j). Unlike the sphere's, the law
// is not a power of the overlap: F grows nearly linearly with alpha, with a logarithmic
// stiffening. With s = F / (pi E*) and w_k = E* (1 - nu_k^2) / E_k (sum 1) it reads
//
//     alpha = s L(s),   L(s) = C - ln s - 1,   C = ln(4 R_w^2 / R*),   ln R_w = sum_k w_k ln R_k,
//
// solved for s by Newton's method (alpha(s) is increasing and concave up to s_max = e^(C-2),
// where L = 1: an overlap beyond alpha_max = s_max, about a radius, gets the force of s_max).
// Tangent stiffness and stored energy in closed form:
//
//     dF/dalpha = pi E* / (L - 1),   E_sn = integral F d alpha = F (alpha - s / 2) / 2.
//
// A wall is flat (R* = R_i); the approach into a half-plane depends on a reference depth, so
// the wall's compression is counted over the disc's own length scale (R_j = R_i): against a
// rigid wall (w_j = 0) this is exact. The tangential spring keeps Mindlin's ratio to the
// normal tangent stiffness, kt = 4 (G*/E*) dF/dalpha (that of the sphere law,
// hertz_mindlin_law.hpp), and the dashpots are the linear law's (c = 2 gamma sqrt(m* k)) on
// the tangent stiffnesses, gamma from the restitution as for a linear spring: the law is
// nearly linear, and the restitution it gives is measured in two-dimensions.md.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "grainlab/contact/material.hpp"
#include "grainlab/contact/normal_response.hpp"
#include "grainlab/contact/restitution.hpp"

namespace grainlab::contact {

struct PlaneHertzLaw {
    static constexpr TangentialForm tangential_form = TangentialForm::incremental;
    struct PairParams {
        double effective_young;  // E*
        double weight_i;         // w_i = E* (1 - nu_i^2) / E_i; w_j = 1 - w_i
        double stiffness_ratio;  // kt / (dF/dalpha) = 4 G* / E*
        double friction;
        double damping_ratio;  // gamma, from the restitution
    };

    static constexpr const char* name = "hertz_mindlin";
    // Not a power law: the growth force and the onset forces, which read these, are refused
    // with it (scenario reader); the values are the nearly linear law's leading order.
    static constexpr double strain_overlap_exponent = 2.0;
    static constexpr double strain_radius_exponent = 0.0;

    static PairParams pair(const Material& a, const Material& b) {
        const double compliance_a = (1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus();
        const double compliance_b = (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus();
        const double young = 1.0 / (compliance_a + compliance_b);
        const double shear = 1.0 / ((2.0 - a.poisson_ratio) / a.shear_modulus +
                                    (2.0 - b.poisson_ratio) / b.shear_modulus);
        return {young, young * compliance_a, 4.0 * shear / young, std::min(a.friction, b.friction),
                linear_damping_ratio(std::min(a.restitution, b.restitution))};
    }

    // s = F / (pi E*) at `overlap`: the root of s L(s) = alpha, clamped at s_max.
    static double load_length(double log_scale, double overlap) {
        const double s_max = std::exp(log_scale - 2.0);
        if (!(overlap > 0.0)) return 0.0;
        if (!(overlap < s_max)) return s_max;
        // The start alpha / L(alpha) lies right of the root (the root is below alpha, where L
        // is larger); s L(s) is concave, so the first step lands left of the root and the
        // next ones rise to it monotonically. The floor at half the last value keeps a step
        // near s_max, where the slope L - 1 vanishes, from leaving s > 0.
        double s = overlap / (log_scale - std::log(overlap) - 1.0);
        for (int k = 0; k < 60; ++k) {
            const double level = log_scale - std::log(s) - 1.0;  // L(s)
            const double step = (overlap - s * level) / (level - 1.0);
            s = std::clamp(s + step, 0.5 * s, s_max);
            if (std::abs(step) <= 1e-15 * s) break;
        }
        return s;
    }

    // C = ln(4 R_w^2 / R*) for the bodies' radii (a wall's: ri).
    static double log_scale(const PairParams& p, double radius_i, double radius_j,
                            double effective_radius) {
        const double log_radius =
            p.weight_i * std::log(radius_i) + (1.0 - p.weight_i) * std::log(radius_j);
        return std::log(4.0) + 2.0 * log_radius - std::log(effective_radius);
    }

    [[gnu::always_inline]] static ContactResponse evaluate(const PairParams& p,
                                                           const ContactKinematics& k,
                                                           ContactHistory& history) {
        const double scale = log_scale(p, k.radius_i, k.radius_j, k.effective_radius);
        const double s = load_length(scale, k.overlap);
        const double level = scale - std::log(s) - 1.0;
        const double fn = std::numbers::pi * p.effective_young * s;
        // At s_max and beyond the force stays: no stiffness (nor dashpots, nor a spring).
        const double kn = level > 1.0 ? std::numbers::pi * p.effective_young / (level - 1.0) : 0.0;
        const double kt = p.stiffness_ratio * kn;
        const double root_mass = 2.0 * p.damping_ratio * std::sqrt(k.effective_mass);
        // E_sn to the overlap the force reached (alpha, or alpha_max beyond it), then the
        // force of s_max over the rest.
        const double reached = s > 0.0 ? s * level : 0.0;
        const double energy = 0.5 * fn * (reached - 0.5 * s) + fn * (k.overlap - reached);
        const NormalSpring spring{fn, energy, root_mass * std::sqrt(kn), kn};
        return assemble_response(k, spring, history, kt, root_mass * std::sqrt(kt), p.friction);
    }
};

}  // namespace grainlab::contact
