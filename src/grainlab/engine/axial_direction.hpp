#pragma once
// The axial direction of a laboratory test and what is read along it, compression positive.
// In 3D it is z: the platen is normal to z, the lateral boundaries to x and y, and the lateral
// stress is their mean (papers 000-002, axisymmetric reading). In the plane it is y: gravity
// and the top plate act along y, the side walls are normal to x and the lateral stress is
// sxx (paper 003, eqs 6.1-6.5: sigma_v on the plate, sigma_h on the side walls).
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {

inline int axial_axis(bool planar) { return planar ? 1 : 2; }

// The lateral axes a test's lateral boundaries hold: x and y in 3D, x in the plane.
inline int lateral_axis_count(bool planar) { return planar ? 1 : 2; }

inline double axial_stress(const Observation& o) {
    const int a = axial_axis(o.planar);
    return o.stress[4 * a];
}

inline double lateral_stress(const Observation& o) {
    return o.planar ? o.stress[0] : 0.5 * (o.stress[0] + o.stress[4]);
}

// The natural axial strain since the run started.
inline double axial_strain(const Observation& o) { return o.strain.normal[axial_axis(o.planar)]; }

}  // namespace grainlab::engine
