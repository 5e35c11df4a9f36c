#pragma once
// The area a wall's stress servo loads, by shape: the face of the sample box a plane wall
// closes, a cylinder's lateral area over the sample height, a mesh's area in contact (paper
// 000; the whole mesh, or the box face it closes, where its servo says so). The servo's
// target force is its target stress times this area, and the stress it reports is its
// compressive force over it.
#include <cstddef>

#include "grainlab/boundary/cylinder_wall.hpp"
#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/engine/sample_geometry.hpp"
#include "grainlab/engine/wall_set.hpp"

namespace grainlab::engine {

inline double servo_area(const WallSet<boundary::PlaneWall>& set, std::size_t w,
                         const SampleGeometry& g) {
    int sign = 0;
    const auto axis = aligned_axis(set.walls[w].normal, sign);
    return axis ? g.face_area(*axis).value_or(0.0) : 0.0;
}

inline double servo_area(const WallSet<boundary::CylinderWall>& set, std::size_t w,
                         const SampleGeometry& g) {
    return set.walls[w].area(g.extent[2].value_or(0.0));
}

// Paper 000: the target force is the target stress times the area in contact (or the whole
// mesh with whole_wall_area). A mesh that touches nothing aims at its whole area, so that it
// approaches the sample at max_speed.
inline double servo_area(const WallSet<boundary::MeshWall>& set, std::size_t w,
                         const SampleGeometry& g) {
    const boundary::MeshWall& m = set.walls[w];
    if (m.servo.sample_face_area)
        if (const auto face = m.aligned_face())
            if (const auto area = g.face_area(face->axis)) return *area;
    const double touched = w < set.contact_area.size() ? set.contact_area[w] : 0.0;
    return m.servo.whole_wall_area || touched == 0.0 ? m.total_area() : touched;
}

}  // namespace grainlab::engine
