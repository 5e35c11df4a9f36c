#pragma once
// What one wall does to the sample at an observed step, for the stage CSV and summary.json:
// the force it exerts on the particles, the compressive force and stress its servo sees
// (with the area the servo divides by), where it is, and how many particles touch it.
#include <cstddef>
#include <string>

#include "grainlab/core/vec3.hpp"

namespace grainlab::engine {

struct WallReading {
    std::string name;
    Vec3 force;                // N, exerted by the wall on the particles in the last step
    double normal_force = 0.0;  // N, its compressive part (along the normal, inwards radial,
                                // along a mesh's servo axis), as the servo measures it
    double area = 0.0;          // m2, the area the servo loads (engine/servo_area.hpp)
    double stress = 0.0;        // Pa, normal_force / area (0 without an area)
    // m: a plane's offset along its normal (n . point), a cylinder's radius, a mesh's offset
    // along its servo axis (or its plane coordinate for a box face).
    double position = 0.0;
    std::size_t contacts = 0;
};

}  // namespace grainlab::engine
