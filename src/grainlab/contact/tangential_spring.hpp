#pragma once
// The tangential spring with Coulomb slip, shared by every contact law, in two forms:
//  - incremental (paper 002 eq 2; PFC, LAMMPS `tangential mindlin/force`): the stored force
//    is rotated and changed by -kt delta;
//  - total (LAMMPS `gran/hertz/history`, `tangential mindlin`; paper 000's LIGGGHTS): the
//    force is -kt xi of the stored displacement xi, rescaled at the Coulomb limit, so a
//    change of kt with the overlap changes the force at a constant xi.
// Paper 002: eq 4 (slip), eq 29 (friction), eq 33 (tangential strain energy).
#include <algorithm>
#include <cmath>

#include "grainlab/contact/contact_state.hpp"

namespace grainlab::contact {

enum class TangentialForm { incremental, total };

struct TangentialOutcome {
    Vec3 force;            // tangential force on body i (spring + dashpot while sticking)
    Vec3 dashpot;          // the dashpot part of `force`
    double strain_step;    // delta E_st
    double friction_step;  // delta E_f
    double stiffness_work;  // delta W_kt, the total form's work of the change of kt (else 0)
    bool sliding;
};

// Rotates the stored spring force into the current contact plane, keeping its magnitude
// (the spring rotates with the contact, as in LAMMPS and PFC). A spring of zero stays as it
// is, one along the normal has no direction in the plane and is dropped. Written with selects
// rather than early returns, so that the batched force loop vectorises (contact_batch.hpp).
inline Vec3 rotate_into_plane(const Vec3& spring, const Vec3& normal) {
    const double magnitude2 = norm2(spring);
    const Vec3 projected = spring - normal * dot(spring, normal);
    const double projected2 = norm2(projected);
    const Vec3 rotated = projected * std::sqrt(magnitude2 / projected2);
    return select(magnitude2 == 0.0, spring, select(projected2 == 0.0, Vec3{}, rotated));
}

// Energy split. With F_old the rotated spring force, d the tangential displacement of the
// step, F_trial the force before the slip check and F_new the force after it, the energy the
// contact receives, -(F_old + F_new)/2 . d, splits exactly into
//   delta E_st = (F_old + F_new)/2 . (F_new - F_old) / kt        (eq 33, signed)
//   delta E_f  = (F_old + F_new)/2 . (F_trial - F_new) / kt      (eq 29)
// for the incremental form, F_trial = F_old - kt d. Eq 29 is written with magnitudes; the
// projection used here is identical when the forces are colinear (steady sliding) and makes
// the split exact, so the ledger closes.
// The total form stores F = -kt xi as well; since its E_st is the closed form
// |F|^2 / (2 kt) = kt |xi|^2 / 2, the last step's kt is |F_old|^2 / (2 E_st,old) and
// xi_old = -F_old / kt_old. With F_trial = -kt (xi_old + d) and kt the present stiffness,
//   delta E_st = |F_new|^2 / (2 kt) - E_st,old,   delta E_f as above,
//   delta W_kt = (kt - kt_old) xi_old . xi_new / 2,   xi_new = -F_new / kt,
// and -(F_old + F_new)/2 . d = delta E_st + delta E_f - delta W_kt exactly: W_kt is the
// energy that the change of kt with the overlap puts into the spring at a constant xi (the
// law's normal force has no term -d(kt |xi|^2 / 2)/d(alpha) that would pay for it), booked
// as a work input (docs/theory/contact-laws.md).
// Inlined into every force loop. Both outcomes, sliding and sticking, are computed and one
// is selected (no branch), so that the batched force loop runs it in SIMD lanes
// (engine/contact_batch.hpp); the selected values are those the branches would give.
template <TangentialForm Form = TangentialForm::incremental>
[[gnu::always_inline]] inline TangentialOutcome update_tangential_spring(
    ContactHistory& history, const ContactKinematics& k, double tangential_stiffness,
    double tangential_damping, double friction, double normal_force) {
    const Vec3 v_normal = k.normal * dot(k.relative_velocity, k.normal);
    const Vec3 v_tangential = k.relative_velocity - v_normal;
    // delta alpha_t of eq 2, the mean of the step's two frames (start_frame.hpp).
    const Vec3 displacement = (v_tangential + k.start_frame_velocity_change * 0.5) * k.time_step;
    const Vec3 old_spring = rotate_into_plane(history.tangential_force, k.normal);
    const double compliance = 1.0 / tangential_stiffness;  // one division for both energies
    // The total form's 1/kt_old (above); kt where the history holds no energy to tell it.
    double old_compliance = compliance;
    if constexpr (Form == TangentialForm::total) {
        const double old2 = norm2(old_spring), old_energy = history.tangential_strain_energy;
        old_compliance = old2 > 0.0 && old_energy > 0.0 ? 2.0 * old_energy / old2 : compliance;
    }
    const Vec3 trial_spring = Form == TangentialForm::total
                                  ? (old_spring * (old_compliance * tangential_stiffness) -
                                     displacement * tangential_stiffness)
                                  : old_spring - displacement * tangential_stiffness;
    const double limit = friction * normal_force;  // eq 4
    const double trial2 = norm2(trial_spring);
    const bool sliding = trial2 > limit * limit;
    // Sliding: slip is decided on the spring alone (PFC), so the spring never holds more than
    // the displacement gave it and the friction increment is never negative; the dashpot
    // does not act.
    const Vec3 slid_spring = trial_spring * (limit / std::sqrt(trial2));
    // Sticking: the dashpot adds to the spring, scaled down if needed so that the applied
    // force stays within mu Fn; its work is booked by the integrator's kicks.
    const Vec3 full_dashpot = v_tangential * (-tangential_damping);
    const double total2 = norm2(trial_spring + full_dashpot);
    const double b2 = norm2(full_dashpot), ab = dot(trial_spring, full_dashpot);
    const double root = std::sqrt(std::max(0.0, ab * ab - b2 * (trial2 - limit * limit)));
    const double shrink = (root - ab) / b2;
    const double dashpot_scale = b2 > 0.0 ? std::clamp(shrink, 0.0, 1.0) : 0.0;
    const Vec3 sticking_dashpot =
        select(total2 > limit * limit, full_dashpot * dashpot_scale, full_dashpot);

    const Vec3 new_spring = select(sliding, slid_spring, trial_spring);
    const Vec3 dashpot = select(sliding, Vec3{}, sticking_dashpot);
    const Vec3 force = select(sliding, slid_spring, trial_spring + sticking_dashpot);
    const Vec3 mean = (old_spring + new_spring) * 0.5;
    const double slip_energy = dot(mean, trial_spring - new_spring) * compliance;
    double strain_step = dot(mean, new_spring - old_spring) * compliance;
    double stiffness_work = 0.0;
    // The total form keeps the closed form E_st itself (the next step reads kt_old from it).
    const double closed_form_energy =
        Form == TangentialForm::total ? 0.5 * norm2(new_spring) * compliance : 0.0;
    if constexpr (Form == TangentialForm::total) {
        strain_step = closed_form_energy - history.tangential_strain_energy;
        // (kt - kt_old) xi_old . xi_new / 2 with xi = -F / kt.
        stiffness_work = 0.5 * (tangential_stiffness - 1.0 / old_compliance) *
                         dot(old_spring, new_spring) * old_compliance * compliance;
    }
    const double friction_step = sliding ? slip_energy : 0.0;
    // No tangential stiffness (a frictionless linear law): no spring, no energy.
    const bool no_spring = tangential_stiffness <= 0.0;
    history.tangential_force = select(no_spring, Vec3{}, new_spring);
    const double stored = Form == TangentialForm::total
                              ? closed_form_energy
                              : history.tangential_strain_energy + strain_step;
    history.tangential_strain_energy = no_spring ? history.tangential_strain_energy : stored;
    return {select(no_spring, Vec3{}, force), select(no_spring, Vec3{}, dashpot),
            no_spring ? 0.0 : strain_step, no_spring ? 0.0 : friction_step,
            no_spring ? 0.0 : stiffness_work, sliding && !no_spring};
}

}  // namespace grainlab::contact
