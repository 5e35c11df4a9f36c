#pragma once
// Readers of the boundary-control tables of a scenario: wall servos, cylinder walls and the
// loading of a periodic cell (see docs/user-guide.md).
#include <filesystem>
#include <vector>

#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/boundary/cylinder_wall.hpp"
#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/io/toml_reader.hpp"

namespace grainlab::io {

// servo = { stress = "100 kPa", relaxation = 0.2, max_speed = "1 mm/s", area = "contact",
//           active = true }
boundary::WallServo read_servo(TableReader t);

// [stages.cell] x = { stress = "500 kPa" }, z = { strain_rate = "1 /s" }, relaxation = 0.2,
// max_strain_rate = "10 /s"; an axis not named is held fixed.
boundary::CellLoading read_cell_loading(TableReader t);

// [[cylinders]] name, axis_point = [x, y, z], radius, radial_velocity, material (index
// given by the caller), servo.
boundary::CylinderWall read_cylinder(TableReader t, contact::MaterialIndex material);

// [[meshes]] name, stl = "face.stl" (relative to the scenario, scale = 1e-3 for mm) or
// box_face = { min = [...], max = [...], axis = "z", side = "high" }, velocity, material
// (index given by the caller), servo, servo_axis. In 2D (space_dimension 2) the shape is
// polylines = [[[x, y], ...], ...] and/or discs = [[x, y, radius], ...] instead.
boundary::MeshWall read_mesh_wall(TableReader t, const std::filesystem::path& scenario_dir,
                                  contact::MaterialIndex material, int space_dimension);

}  // namespace grainlab::io
