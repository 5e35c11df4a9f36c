#pragma once
// Particle CSV files: a header row naming the columns, then one particle per row.
// Required columns x,y,z,r (metres); optional vx,vy,vz (m/s), wx,wy,wz (rad/s), material
// (a material name or a zero-based index into the scenario's materials), and for ellipses in
// 2D b (the other semi-axis, m) and angle (of the semi-axis r from x, counter-clockwise,
// rad; 0 without the column). A record keeps r the larger semi-axis: r < b is read as the
// same ellipse with the axes swapped and the angle a quarter turn on.
#include <string>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::io {

struct ParticleRecord {
    Vec3 position;
    double radius = 0.0;
    Vec3 velocity;
    Vec3 angular_velocity;
    double semi_minor = 0.0;   // an ellipse's other semi-axis; 0 without the column b
    double orientation = 0.0;  // rad
    std::string material;  // empty when the file has no material column
    std::size_t line = 0;  // line of the file it was read from (1 is the header), for messages
};

// Reads and validates a particle CSV. Throws InputError naming the file, the line, what was
// expected and what was found (missing column, non-number, non-positive radius, ...).
std::vector<ParticleRecord> read_particle_csv(const std::string& path);

}  // namespace grainlab::io
