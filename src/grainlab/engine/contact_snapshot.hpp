#pragma once
// The particle-pair contacts of the present state with their forces, for output (VTK
// snapshots). Contact forces are not stored; each touching pair is re-evaluated by the run's
// contact law with a zero time step on a copy of its history, so the tangential spring
// is the stored one and nothing in the simulation changes. The dashpot parts use the
// present velocities (the force sweep of the last step used those of mid-step).
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"
#include "grainlab/engine/contact_record.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {


// Touching particle pairs in the order of the contact store (a pair across a periodic face
// once, with the branch vector to j's image).
std::vector<ContactRecord> contact_snapshot(const Simulation& sim);

// Particle-wall contacts (planes, cylinders, meshes, each in the order of its contact list),
// re-evaluated the same way on copies of the particles and walls.
std::vector<ContactRecord> wall_contact_snapshot(const Simulation& sim);

}  // namespace grainlab::engine
