#pragma once
// Linear spring contact with Coulomb friction and no tension (paper 001, eqs 4-5, PFC linear
// model): Fn = kn alpha, delta Ft = -ks delta alpha_t, |Ft| <= mu Fn. Optional viscous damping
// in both directions, set from a coefficient of restitution.
#include <cmath>

#include "grainlab/contact/material.hpp"
#include "grainlab/contact/normal_response.hpp"
#include "grainlab/contact/restitution.hpp"

namespace grainlab::contact {

// The tangential spring is the incremental one: with a constant ks the total form
// (tangential_spring.hpp) gives the same forces and energies, so the law has one form.
struct LinearLaw {
    static constexpr TangentialForm tangential_form = TangentialForm::incremental;
    struct PairParams {
        double normal_stiffness;  // kn of the contact (bodies' stiffnesses in series)
        double shear_stiffness;   // ks of the contact
        double friction;
        double damping_ratio;     // gamma, from the restitution
    };

    static constexpr const char* name = "linear";
    // E_sn = kn alpha^2 / 2 ~ alpha^2 R*^0 (engine/growth_force.hpp).
    static constexpr double strain_overlap_exponent = 2.0;
    static constexpr double strain_radius_exponent = 0.0;

    static double in_series(double a, double b) { return a * b / (a + b); }

    static PairParams pair(const Material& a, const Material& b) {
        const double e = std::min(a.restitution, b.restitution);
        return {in_series(a.normal_stiffness, b.normal_stiffness),
                in_series(a.shear_stiffness, b.shear_stiffness), std::min(a.friction, b.friction),
                linear_damping_ratio(e)};
    }

    [[gnu::always_inline]] static ContactResponse evaluate(const PairParams& p,
                                                           const ContactKinematics& k,
                                                           ContactHistory& history) {
        const double fn = p.normal_stiffness * k.overlap;
        const double root_mass = 2.0 * p.damping_ratio * std::sqrt(k.effective_mass);
        const NormalSpring spring{fn, 0.5 * fn * k.overlap,
                                  root_mass * std::sqrt(p.normal_stiffness), p.normal_stiffness};
        return assemble_response(k, spring, history, p.shear_stiffness,
                                 root_mass * std::sqrt(p.shear_stiffness), p.friction);
    }
};

}  // namespace grainlab::contact
