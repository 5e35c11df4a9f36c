#pragma once
// The dissipative parts of each particle's force and torque, kept apart so that the
// integrator can book the work each one does. Each part is empty when its mechanism is off,
// so a run without damping pays nothing for it.
#include <vector>

#include "grainlab/core/vec3.hpp"
#include "grainlab/core/vec3f.hpp"

namespace grainlab::engine {

struct ForceTorque {
    std::vector<Vec3> force, torque;

    bool enabled() const { return !force.empty(); }
    void reset(std::size_t n) {
        force.assign(n, Vec3{});
        torque.assign(n, Vec3{});
    }
    void disable() {
        force = {};
        torque = {};
    }
    std::size_t bytes() const { return (force.capacity() + torque.capacity()) * sizeof(Vec3); }
};

// The contact dashpots. A half kick v -> v + dv books F_d . (v + dv/2) per particle
// (integrator.hpp). Writing v = v_f + k dv, with v_f the velocity the force loop saw and k
// the half kicks since (0 or 1), that is F_d . v_f + (k + 1/2) F_d . dv. The force loops book
// the first term per contact at full precision, F_d . (v_i - v_j) + T_d,i . w_i + T_d,j . w_j
// = F_d . (relative velocity of the contact points), summed into `power`; the kicks need the
// per-particle sums only for the second term, a Δt² correction, which single precision
// carries to a relative 6e-8 of itself (24 B per particle instead of 48).
struct DashpotSums {
    std::vector<Vec3f> force, torque;  // per particle
    double power = 0.0;                // sum of F_d . v_f over the contacts (W)
    int kicks_since_forces = 0;

    bool enabled() const { return !force.empty(); }
    void disable() { *this = {}; }
    // A contact's dashpot force on i and the moments it exerts on i and j (j gets -f),
    // already rounded to single precision (the batched force loop rounds them in its SIMD
    // lanes; the sums are the same as adding the double values one by one).
    void add_pair(std::uint32_t i, std::uint32_t j, const Vec3f& f, const Vec3f& moment_i,
                  const Vec3f& moment_j) {
        force[i] += f;
        force[j] -= f;
        torque[i] += moment_i;
        torque[j] += moment_j;
    }
    std::size_t bytes() const { return (force.capacity() + torque.capacity()) * sizeof(Vec3f); }
};

struct DissipativeForces {
    ForceTorque local;     // Cundall local damping
    ForceTorque viscous;   // global viscous damping
    DashpotSums dashpot;   // contact dashpots, summed per particle

    std::size_t bytes() const { return local.bytes() + viscous.bytes() + dashpot.bytes(); }
};

}  // namespace grainlab::engine
