#pragma once
// The particle-pair contacts of the present state with their forces, for output (VTK
// snapshots). Contact forces are not stored; each touching pair is re-evaluated by the run's
// contact law with a zero time step on a copy of its history, so the tangential spring
// is the stored one and nothing in the simulation changes. The dashpot parts use the
// present velocities (the force sweep of the last step used those of mid-step).
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {

struct ContactRecord {
    std::uint32_t first = 0, second = 0;  // storage indices of i and j (ids: particles().id)
    Vec3 branch;                          // from i's centre to the centre of j's image
    Vec3 normal;                          // unit, from i towards j
    double overlap = 0.0;
    Vec3 force_on_i;                // total contact force on i (j gets the opposite)
    double normal_force = 0.0;      // |Fn| >= 0
    double tangential_force = 0.0;  // |Ft|
    // At the Coulomb limit: the law slips, or the spring holds mu |Fn| to within
    // `coulomb_limit_tolerance` (relative), as it does after a slip in the last step.
    bool sliding = false;
};

inline constexpr double coulomb_limit_tolerance = 1e-9;

// Touching particle pairs in the order of the contact store (a pair across a periodic face
// once, with the branch vector to j's image).
std::vector<ContactRecord> contact_snapshot(const Simulation& sim);

}  // namespace grainlab::engine
