#pragma once
// The energy ledger: every joule that enters, is stored in, or leaves the sample, booked
// where the forces are computed. Cumulative terms (work, dissipation) are summed step by
// step; stored and kinetic terms are the current state. The balance follows paper 002,
// eq 37, generalised to gravity, damping, radius growth and particle removal:
//   energy_error = (E_stored + E_kin)_initial + W_boundary + W_gravity + W_growth
//                + W_tangential_stiffness
//                - (E_strain_n + E_strain_t + E_kin_t + E_kin_r)
//                - (E_friction + E_damp_local + E_damp_viscous + E_damp_contact)
//                - E_removed.
#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

namespace grainlab::energy {

struct EnergyLedger {
    double W_boundary = 0.0;      // work done by walls or the cell on the sample (eq 12)
    double W_gravity = 0.0;       // work done by gravity
    double W_growth = 0.0;        // energy put in by radius growth (engine/radius_growth.hpp)
    // Work of the change of kt with the overlap in the total tangential form (zero in the
    // incremental one): contact/tangential_spring.hpp.
    double W_tangential_stiffness = 0.0;
    double E_kin_t = 0.0;         // eq 27
    double E_kin_r = 0.0;         // eq 28
    double E_strain_n = 0.0;      // eq 34 with eq 31 (Hertz) or Fn^2 / (2 kn) (linear)
    double E_strain_t = 0.0;      // eq 35
    double E_friction = 0.0;      // eq 36, plus the residual E_st of contacts that opened
    double E_damp_local = 0.0;    // work removed by local non-viscous damping
    double E_damp_viscous = 0.0;  // work removed by global viscous damping
    double E_damp_contact = 0.0;  // work removed by contact dashpots
    double E_removed = 0.0;       // kinetic and strain energy that left with removed particles
    double initial_energy = 0.0;  // stored + kinetic when the ledger was opened

    double stored() const { return E_strain_n + E_strain_t; }
    double kinetic() const { return E_kin_t + E_kin_r; }
    double dissipated() const { return E_friction + E_damp_local + E_damp_viscous + E_damp_contact; }
    double work_in() const { return W_boundary + W_gravity + W_growth + W_tangential_stiffness; }
    double error() const {
        return initial_energy + work_in() - stored() - kinetic() - dissipated() - E_removed;
    }

    // Sets the reference state: work and dissipation start from zero here.
    void open() {
        W_boundary = W_gravity = W_growth = W_tangential_stiffness = 0.0;
        E_friction = E_damp_local = E_damp_viscous = E_damp_contact = E_removed = 0.0;
        initial_energy = stored() + kinetic();
    }

    // Largest magnitude among the terms, the scale against which the error is judged.
    double largest_term() const {
        const std::array<double, 14> t{W_boundary,     W_gravity,      W_growth,   E_kin_t,
                                       E_kin_r,        E_strain_n,     E_strain_t, E_friction,
                                       E_damp_local,   E_damp_viscous, E_damp_contact,
                                       E_removed,      W_tangential_stiffness, initial_energy};
        double m = 0.0;
        for (double v : t) m = std::max(m, std::abs(v));
        return m;
    }

    // Column names, in the DESIGN.md order with the sample-preparation terms W_growth and
    // E_removed and the total tangential form's W_tangential_stiffness added before
    // energy_error, and their values.
    static constexpr std::array<std::string_view, 14> column_names{
        "W_boundary",     "W_gravity",  "E_kin_t",   "E_kin_r",
        "E_strain_n",     "E_strain_t", "E_friction", "E_damp_local",
        "E_damp_viscous", "E_damp_contact", "W_growth", "E_removed",
        "W_tangential_stiffness", "energy_error"};
    std::array<double, 14> values() const {
        return {W_boundary,     W_gravity,      E_kin_t,  E_kin_r,   E_strain_n,
                E_strain_t,     E_friction,     E_damp_local, E_damp_viscous,
                E_damp_contact, W_growth,       E_removed, W_tangential_stiffness, error()};
    }
};

}  // namespace grainlab::energy
