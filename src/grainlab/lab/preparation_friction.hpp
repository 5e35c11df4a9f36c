#pragma once
// The friction a sample is prepared with (paper 001's "fric = 0.05", paper 002's mu_prep):
// the particles' materials take it while the preparation runs, the walls keep theirs, and
// the test friction comes back afterwards.
#include <cstdint>
#include <set>
#include <vector>

#include "grainlab/contact/material.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::lab {

// The materials with the particles' friction set to `friction` (walls keep theirs).
inline std::vector<contact::Material> with_particle_friction(const engine::Simulation& sim,
                                                             double friction) {
    std::vector<contact::Material> m = sim.materials();
    std::set<std::uint16_t> used(sim.particles().material.begin(), sim.particles().material.end());
    for (std::uint16_t k : used) m[k].friction = friction;
    return m;
}

}  // namespace grainlab::lab
