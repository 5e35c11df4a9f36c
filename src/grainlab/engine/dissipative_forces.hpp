#pragma once
// The dissipative parts of each particle's force and torque, kept apart so that the
// integrator can book the work each one does. Each pair of arrays is empty when that
// mechanism is off, so a run without damping pays nothing for it.
#include <vector>

#include "grainlab/core/vec3.hpp"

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

struct DissipativeForces {
    ForceTorque local;    // Cundall local damping
    ForceTorque viscous;  // global viscous damping
    ForceTorque dashpot;  // contact dashpots, summed per particle

    std::size_t bytes() const { return local.bytes() + viscous.bytes() + dashpot.bytes(); }
};

}  // namespace grainlab::engine
