#pragma once
// An infinite rigid plane that particles touch on the side its normal points to. It is a
// contact partner of infinite mass and uses the run's contact law with its own material
// (so its friction and stiffness may differ from the particles'). It may move at a
// prescribed velocity; the work it does is booked in W_boundary.
#include <string>

#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

struct PlaneWall {
    std::string name;
    Vec3 point;                      // a point of the plane
    Vec3 normal;                     // unit normal, pointing towards the particles
    Vec3 velocity;                   // prescribed translation velocity (m/s)
    contact::MaterialIndex material = 0;

    // Signed distance of a point from the plane (positive on the particles' side).
    double distance(const Vec3& x) const { return dot(x - point, normal); }
};

}  // namespace grainlab::boundary
