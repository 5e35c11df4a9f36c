#pragma once
// Writes the contact network as a VTK XML PolyData (.vtp): one line per particle-pair contact
// from the centre of i to the centre of j's image (so a contact across a periodic face has
// its true length; its second point may lie outside the box). Cell data: particle_ids (i, j),
// normal_force and tangential_force (magnitudes, N), normal (unit, i towards j), force (on
// i, N), overlap (m) and sliding (1 at the Coulomb limit, otherwise 0).
#include <ostream>
#include <span>

#include "grainlab/core/particles.hpp"
#include "grainlab/engine/contact_snapshot.hpp"

namespace grainlab::io {

void write_vtk_contacts(std::ostream& out, const ParticleStore& particles,
                        std::span<const engine::ContactRecord> contacts);

}  // namespace grainlab::io
