#pragma once
// Simplified Hertz-Mindlin contact (paper 002, eqs 1-4, after Itasca 2008):
//   Fn = 4 G rg / (3 (1 - nu)) alpha^(3/2),  kt = 4 G rg / (2 - nu) sqrt(alpha),  rg = sqrt(R*),
// written for unlike bodies with the usual mixing, 1/E* = sum (1 - nu^2)/E and
// 1/G* = sum (2 - nu)/G: Fn = 4/3 E* sqrt(R*) alpha^(3/2), kt = 8 G* sqrt(R* alpha), which
// reduces to eqs 1 and 3 for like materials. Optional Tsuji-type dashpots set from the
// restitution. The tangential spring is incremental (eq 2) or total (tangential_spring.hpp).
#include <cmath>
#include <numbers>

#include "grainlab/contact/material.hpp"
#include "grainlab/contact/normal_response.hpp"
#include "grainlab/contact/restitution.hpp"

namespace grainlab::contact {

// Per material pair, the same for both tangential forms.
struct HertzMindlinParams {
    double effective_young;  // E*
    double effective_shear;  // G*
    double friction;
    double damping_factor;   // 2 sqrt(5/6) beta
    // The dashpots c = damping_factor sqrt(m* k) with k = 2 E* a (normal) and 8 G* a
    // (tangential) share sqrt(m* a); these are the remaining factors, so that a contact
    // takes one square root for both.
    double normal_damping_scale;      // damping_factor sqrt(2 E*)
    double tangential_damping_scale;  // damping_factor sqrt(8 G*)
};

template <TangentialForm Form>
struct HertzMindlin {
    static constexpr TangentialForm tangential_form = Form;
    using PairParams = HertzMindlinParams;

    static constexpr const char* name = "hertz_mindlin";
    // E_sn = 8/15 E* sqrt(R*) alpha^(5/2) (eq 31 with eq 1) (engine/growth_force.hpp).
    static constexpr double strain_overlap_exponent = 2.5;
    static constexpr double strain_radius_exponent = 0.5;

    static PairParams pair(const Material& a, const Material& b) {
        const double inv_e = (1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus() +
                             (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus();
        const double inv_g =
            (2.0 - a.poisson_ratio) / a.shear_modulus + (2.0 - b.poisson_ratio) / b.shear_modulus;
        const double young = 1.0 / inv_e, shear = 1.0 / inv_g;
        const double damping = hertz_damping_factor(std::min(a.restitution, b.restitution));
        return {young, shear, std::min(a.friction, b.friction), damping,
                damping * std::sqrt(2.0 * young), damping * std::sqrt(8.0 * shear)};
    }

    static double normal_force(const PairParams& p, double effective_radius, double overlap) {
        return 4.0 / 3.0 * p.effective_young * std::sqrt(effective_radius) * overlap *
               std::sqrt(overlap);  // eq 1
    }

    [[gnu::always_inline]] static ContactResponse evaluate(const PairParams& p,
                                                           const ContactKinematics& k,
                                                           ContactHistory& history) {
        const double contact_radius = std::sqrt(k.effective_radius * k.overlap);  // sqrt(R* a)
        const double normal_tangent = 2.0 * p.effective_young * contact_radius;   // dFn/dalpha
        const double fn = 4.0 / 3.0 * p.effective_young * contact_radius * k.overlap;
        const double kt = 8.0 * p.effective_shear * contact_radius;               // eq 3
        const double root_mass_radius = std::sqrt(k.effective_mass * contact_radius);
        const NormalSpring spring{fn, 0.4 * fn * k.overlap,  // eq 31: E_sn = 2/5 Fn alpha
                                  p.normal_damping_scale * root_mass_radius, normal_tangent};
        return assemble_response<Form>(k, spring, history, kt,
                                 p.tangential_damping_scale * root_mass_radius, p.friction);
    }
};

using HertzMindlinLaw = HertzMindlin<TangentialForm::incremental>;
using HertzMindlinTotalLaw = HertzMindlin<TangentialForm::total>;

// Rayleigh time of a sphere of radius r (Li et al. 2005 form used by LIGGGHTS and PFC users):
// T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766).
inline double rayleigh_time(double radius, double density, double shear_modulus,
                            double poisson_ratio) {
    return std::numbers::pi * radius * std::sqrt(density / shear_modulus) /
           (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace grainlab::contact
