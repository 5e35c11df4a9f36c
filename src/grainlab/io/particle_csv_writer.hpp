#pragma once
// Writes particles in the format read_particle_csv() reads (x,y,z,r,vx,vy,vz,wx,wy,wz,
// material by name), one row per particle in id order, numbers at full precision, so a
// stage's final state can seed another scenario. Contact history is not included.
#include <ostream>
#include <vector>

#include "grainlab/contact/material.hpp"
#include "grainlab/core/particles.hpp"

namespace grainlab::io {

void write_particle_csv(std::ostream& out, const ParticleStore& particles,
                        const std::vector<contact::Material>& materials);

}  // namespace grainlab::io
