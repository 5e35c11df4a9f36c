#pragma once
// Every field of an Observation, member by member, for the files that keep one: saved states
// (engine/simulation_state.cpp) and the rows of an interrupted test (lab/stage_progress.cpp).
// The struct has padding after its flags, so it is never written whole; a new field must be
// listed here, which the size check below recalls (a flag can take padding and escape it).
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {

static_assert(sizeof(Observation) == 200, "list the new Observation field below");

template <class Io, class O>  // O: Observation, or const Observation when writing
void visit_observation_fields(Io& io, O& o) {
    io(o.contacts);
    io(o.coordination);
    io(o.mechanical_coordination);
    io(o.sliding_fraction);
    io(o.mean_normal_force);
    io(o.unbalanced_force_ratio);
    io(o.kinetic_energy_mechanical);
    io(o.has_stress);
    io(o.planar);
    io(o.volume);
    io(o.stress);
    io(o.void_ratio);
    io(o.strain);  // two Vec3: normal and shear strains, no padding
}

}  // namespace grainlab::engine
