#pragma once
// What one sweep over the contacts adds up: the ledger terms of this step, the worst
// overlap (for the numerical health check) and, on observed steps, the micro quantities.
#include <array>
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::engine {

struct ContactTally {
    double strain_normal = 0.0;      // sum of E_sn (state)
    double strain_tangential = 0.0;  // sum of per-contact E_st (state, eq 35)
    double friction_step = 0.0;      // eq 29 summed, plus residuals of opened contacts
    double worst_overlap_ratio = 0.0;  // overlap / smaller radius
    std::uint32_t worst_first = 0, worst_second = 0;  // storage indices (second: wall index)
    bool worst_is_wall = false;

    // Steps that need the stress (observed steps, deforming or servo-controlled cells).
    std::array<double, 9> stress_sum{};  // sum of f_a l_b (force on j, branch i->j) = V sigma
    Vec3 axis_stiffness_sum;             // sum of k n_a^2 l_a^2 (servo gains)

    // Observed steps only.
    std::size_t contacts = 0;
    std::size_t sliding = 0;
    double normal_force_sum = 0.0;  // sum of |Fn| over particle pairs

    void note_overlap(double ratio, std::uint32_t a, std::uint32_t b, bool wall) {
        if (ratio > worst_overlap_ratio) {
            worst_overlap_ratio = ratio;
            worst_first = a;
            worst_second = b;
            worst_is_wall = wall;
        }
    }
};

}  // namespace grainlab::engine
