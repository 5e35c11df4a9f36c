#pragma once
// Assembles a contact response from an elastic normal force, a normal dashpot and the
// tangential spring; the parts every law shares.
#include <algorithm>

#include "grainlab/contact/contact_state.hpp"
#include "grainlab/contact/tangential_spring.hpp"

namespace grainlab::contact {

struct NormalSpring {
    double elastic_force;  // |Fn| of the spring alone
    double strain_energy;  // closed-form E_sn
    double damping;        // dashpot coefficient c_n (N s/m)
    double stiffness;      // tangent stiffness dFn/dalpha
};

// Inlined into every force loop: as a call it costs a quarter of the pair loop.
template <TangentialForm Form = TangentialForm::incremental>
[[gnu::always_inline]] inline ContactResponse assemble_response(
    const ContactKinematics& k, const NormalSpring& spring, ContactHistory& history,
    double tangential_stiffness, double tangential_damping, double friction) {
    const double approach_speed = dot(k.relative_velocity, k.normal);  // > 0 while closing
    // No tension: the dashpot may at most cancel the spring (paper 001, linear model).
    const double normal_force =
        std::max(0.0, spring.elastic_force + spring.damping * approach_speed);
    const TangentialOutcome t = update_tangential_spring<Form>(
        history, k, tangential_stiffness, tangential_damping, friction, normal_force);
    return {t.force - k.normal * normal_force,
            t.dashpot - k.normal * (normal_force - spring.elastic_force),
            normal_force,
            spring.stiffness,
            normal_force > 0.0 ? spring.damping : 0.0,
            spring.strain_energy,
            t.strain_step,
            t.friction_step,
            t.stiffness_work,
            t.sliding};
}

}  // namespace grainlab::contact
