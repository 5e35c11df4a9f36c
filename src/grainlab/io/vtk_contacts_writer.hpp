#pragma once
// Writes the contact network as a VTK XML PolyData (.vtp): one line per particle-pair contact
// from the centre of i to the centre of j's image (so a contact across a periodic face has
// its true length; its second point may lie outside the box), and one per particle-wall
// contact from the particle's centre to the wall's surface. Cell data: particle_ids (i, j;
// i twice for a wall contact), normal_force and tangential_force (magnitudes, N), normal
// (unit, i towards j or the wall), force (on i, N), overlap (m), sliding (1 at the Coulomb
// limit, otherwise 0), wall_contact (1 for a wall contact) and wall (its wall number:
// planes, cylinders, meshes in scenario order; -1 for a particle pair).
#include <ostream>
#include <span>

#include "grainlab/core/particles.hpp"
#include "grainlab/engine/contact_snapshot.hpp"

namespace grainlab::io {

void write_vtk_contacts(std::ostream& out, const ParticleStore& particles,
                        std::span<const engine::ContactRecord> contacts);

}  // namespace grainlab::io
