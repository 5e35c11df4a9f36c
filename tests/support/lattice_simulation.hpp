#pragma once
// A simulation of a jittered-lattice sample in its periodic box (lattice_packing.hpp), as
// the cell tests build it: one material, a time step of `step_fraction` of the stability
// estimate, and local damping.
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/engine/time_step.hpp"
#include "support/lattice_packing.hpp"

namespace grainlab::testing {

// 512 spheres (8 per side) at `spacing_ratio` radii with `jitter_ratio` jitter.
inline engine::Simulation periodic_lattice_simulation(double spacing_ratio, double jitter_ratio,
                                                      const contact::Material& material,
                                                      contact::LawKind law, double local_damping,
                                                      double step_fraction = 0.2) {
    LatticeSpec spec;
    spec.cells_per_side = 8;
    spec.spacing_ratio = spacing_ratio;
    spec.jitter_ratio = jitter_ratio;
    const auto sample = lattice_sample(spec);
    const std::vector<contact::Material> materials{material};
    engine::SimulationSettings s;
    s.time_step = step_fraction * engine::estimate_time_step(law, materials, sample.particles).stable;
    s.damping.local_coefficient = local_damping;
    return engine::Simulation(sample.particles, materials, law, s, sample.box);
}

}  // namespace grainlab::testing
