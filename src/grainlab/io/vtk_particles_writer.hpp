#pragma once
// Writes the particles as a VTK XML UnstructuredGrid (.vtu) of vertex cells, one per particle
// in id order; points are the centres. Point data: id, radius, velocity, angular_velocity,
// force (the total force of the last step: contacts, walls, gravity and damping) and
// material (index in scenario order, as in summary.json's materials).
#include <ostream>

#include "grainlab/core/particles.hpp"

namespace grainlab::io {

void write_vtk_particles(std::ostream& out, const ParticleStore& particles);

}  // namespace grainlab::io
