#pragma once
// What one sweep over the contacts adds up: the ledger terms of this step, the worst
// overlap (for the numerical health check) and, on observed steps, the micro quantities.
#include <array>
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::engine {

// A particle's contact number, saturating: the observations only tell 0, 1 and more apart
// (Thornton's mechanical coordination), so a byte is enough.
inline void count_contact(std::uint8_t& count) { count += count < 255 ? 1 : 0; }

struct ContactTally {
    double strain_normal = 0.0;      // sum of E_sn (state)
    double strain_tangential = 0.0;  // sum of per-contact E_st (state, eq 35)
    double friction_step = 0.0;      // eq 29 summed, plus residuals of opened contacts
    double stiffness_work = 0.0;     // delta W_kt summed (total tangential form only)
    double dashpot_power = 0.0;      // sum of F_d . v over the contacts (dissipative_forces.hpp)
    double worst_overlap_ratio = 0.0;  // overlap / smaller radius
    std::uint32_t worst_first = 0, worst_second = 0;  // storage indices (second: wall index)
    bool worst_is_wall = false;

    // Steps that need the stress (observed steps, deforming or servo-controlled cells).
    std::array<double, 9> stress_sum{};  // sum of f_a l_b (force on j, branch i->j) = V sigma
    Vec3 axis_stiffness_sum;             // sum of k n_a^2 l_a^2 (servo gains)
    // sum of k (d overlap / d eps) |l|: the change of trace(V sigma) per unit relative growth
    // eps of every radius at fixed centres (the gain of the growth servo, lab/growth_stage.hpp)
    double growth_stiffness_sum = 0.0;

    // Observed steps only.
    std::size_t contacts = 0;
    std::size_t sliding = 0;
    double normal_force_sum = 0.0;  // sum of |Fn| over particle pairs

    // Keeps the largest overlap / radius. The division is only done for a candidate: an
    // overlap below the present worst times the radius (with a margin wider than the
    // round-off of either side) cannot beat it, so the outcome is that of dividing always.
    void note_overlap(double overlap, double radius, std::uint32_t a, std::uint32_t b,
                      bool wall) {
        if (overlap < worst_overlap_ratio * radius * (1.0 - 1e-12)) return;
        const double ratio = overlap / radius;
        if (ratio > worst_overlap_ratio) {
            worst_overlap_ratio = ratio;
            worst_first = a;
            worst_second = b;
            worst_is_wall = wall;
        }
    }

    // Adds the tally of a later part of the same sweep (chunks are added in list order, so
    // the worst overlap is the first of the largest, as in one serial sweep).
    // A pair's share of the Love-Weber sum (f on j times the branch from i to j) and of the
    // servos' axis stiffness (k (n_a l_a)^2), as every pair path books it.
    void add_pair_stress(const Vec3& f_on_j, const Vec3& branch, const Vec3& normal,
                         double normal_stiffness) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) stress_sum[3 * a + b] += f_on_j[a] * branch[b];
        for (int a = 0; a < 3; ++a) {
            const double reach_a = normal[a] * branch[a];
            axis_stiffness_sum[a] += normal_stiffness * reach_a * reach_a;
        }
    }

    // An observed step's count of a touching pair i, j.
    void add_pair_observation(bool is_sliding, double normal_force, std::uint32_t i,
                              std::uint32_t j, std::vector<std::uint8_t>& contact_count) {
        ++contacts;
        sliding += is_sliding ? 1 : 0;
        normal_force_sum += normal_force;
        count_contact(contact_count[i]);
        count_contact(contact_count[j]);
    }

    void add(const ContactTally& o) {
        strain_normal += o.strain_normal;
        strain_tangential += o.strain_tangential;
        friction_step += o.friction_step;
        stiffness_work += o.stiffness_work;
        dashpot_power += o.dashpot_power;
        if (o.worst_overlap_ratio > worst_overlap_ratio) {
            worst_overlap_ratio = o.worst_overlap_ratio;
            worst_first = o.worst_first;
            worst_second = o.worst_second;
            worst_is_wall = o.worst_is_wall;
        }
        for (std::size_t k = 0; k < stress_sum.size(); ++k) stress_sum[k] += o.stress_sum[k];
        axis_stiffness_sum += o.axis_stiffness_sum;
        growth_stiffness_sum += o.growth_stiffness_sum;
        contacts += o.contacts;
        sliding += o.sliding;
        normal_force_sum += o.normal_force_sum;
    }
};

}  // namespace grainlab::engine
