#pragma once
// The shared peer benchmark packing (../shared/bench/peers/packings/dense_N.{csv,json}):
// positions and radii in grainlab's particle-CSV form plus a JSON side file with the box,
// material, time step, skin and step counts that LAMMPS, LIGGGHTS and YADE were run with.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/contact/material.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::bench {

struct DensePacking {
    std::vector<Vec3> position;
    std::vector<double> radius;
    boundary::PeriodicBox box;
    contact::Material material;
    double time_step = 0.0;
    double skin = 0.0;
    Vec3 gravity;
    long untimed_steps = 0;
    long timed_steps = 0;

    std::size_t size() const { return position.size(); }
};

// Reads `prefix.csv` and `prefix.json`. Throws InputError when either is missing or
// malformed, or when the JSON does not describe a fully periodic box.
DensePacking read_dense_packing(const std::filesystem::path& prefix);

// Tiles the periodic packing copies[a] times along each axis. The packing is periodic, so
// the copies fit together seamlessly: contacts across the old periodic faces become
// contacts between neighbouring copies and the contact network per particle is unchanged.
DensePacking replicate(const DensePacking& packing, const std::array<int, 3>& copies);

// Solid spheres of the packing's material (material index 0), at rest.
ParticleStore make_particles(const DensePacking& packing);

}  // namespace grainlab::bench
