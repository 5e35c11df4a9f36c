#pragma once
// Assembles a contact response from an elastic normal force, a normal dashpot and the
// tangential spring; the parts every law shares.
#include <algorithm>

#include "grainlab/contact/contact_state.hpp"
#include "grainlab/contact/tangential_spring.hpp"

namespace grainlab::contact {

struct NormalSpring {
    double elastic_force;   // |Fn| of the spring alone
    double strain_energy;   // closed-form E_sn
    double damping;         // dashpot coefficient c_n (N s/m)
    double stiffness;       // tangent stiffness dFn/dalpha
};

inline ContactResponse assemble_response(const ContactKinematics& k, const NormalSpring& spring,
                                         ContactHistory& history, double tangential_stiffness,
                                         double tangential_damping, double friction) {
    ContactResponse r{};
    const double approach_speed = dot(k.relative_velocity, k.normal);  // > 0 while closing
    // No tension: the dashpot may at most cancel the spring (paper 001, linear model).
    const double normal_force =
        std::max(0.0, spring.elastic_force + spring.damping * approach_speed);
    r.normal_force = normal_force;
    r.normal_stiffness = spring.stiffness;
    r.normal_strain_energy = spring.strain_energy;
    const TangentialOutcome t = update_tangential_spring(history, k, tangential_stiffness,
                                                         tangential_damping, friction, normal_force);
    r.force_on_i = t.force - k.normal * normal_force;
    r.tangential_energy_step = t.strain_step;
    r.friction_step = t.friction_step;
    r.dashpot_on_i = t.dashpot - k.normal * (normal_force - spring.elastic_force);
    r.sliding = t.sliding;
    return r;
}

}  // namespace grainlab::contact
