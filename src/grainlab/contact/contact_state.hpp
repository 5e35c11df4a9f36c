#pragma once
// What a contact law sees (kinematics computed once per contact), what it keeps between
// steps (history), and what it returns (forces and this step's energy increments).
#include "grainlab/core/vec3.hpp"

namespace grainlab::contact {

struct ContactKinematics {
    Vec3 normal;               // unit vector from body i towards body j
    double overlap;            // alpha_n > 0 (paper 002, eq 1)
    double effective_radius;   // R* = ri rj / (ri + rj); ri for a wall
    double effective_mass;     // m* = mi mj / (mi + mj); mi for a wall
    Vec3 relative_velocity;    // velocity of i's contact point relative to j's
    double time_step;
    // The tangential velocity of the previous frame less this one's (start_frame.hpp); zero
    // where the caller does not reconstruct it (the spring then takes the new frame's).
    Vec3 start_frame_velocity_change{};
    // The bodies' radii (a wall's is ri): the plane's Hertz law reads them separately
    // (plane_hertz_law.hpp), so every engine site sets them; the others read R* alone.
    double radius_i = 0.0, radius_j = 0.0;
};

// Only what the next step needs: the ledger sums the friction of each step (eq 29) as it is
// booked, so no per-contact friction total is kept.
struct ContactHistory {
    Vec3 tangential_force;            // elastic shear spring force on body i (paper 002, eq 2)
    double tangential_strain_energy;  // E_st of this contact (eq 32)
};

struct ContactResponse {
    Vec3 force_on_i;                // total contact force on body i (j gets the opposite)
    Vec3 dashpot_on_i;              // the viscous part of force_on_i (its work is booked by
                                    // the integrator's kicks, see engine/integrator.hpp)
    double normal_force;            // |Fn| actually applied, >= 0 (no tension)
    double normal_stiffness;        // dFn/dalpha of the spring (for servo gains)
    double normal_damping;          // c_n of the dashpot where it acts, else 0 (servo gains)
    double normal_strain_energy;    // E_sn of this contact now (closed form, eq 31)
    double tangential_energy_step;  // delta E_st this step (eq 33)
    double friction_step;           // delta E_f this step (eq 29)
    double stiffness_work;          // delta W_kt this step (total tangential form; else 0)
    bool sliding;                   // |Ft trial| > mu |Fn| (eq 4 invoked)
};

}  // namespace grainlab::contact
