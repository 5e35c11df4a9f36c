#pragma once
// Homogeneous deformation of a periodic cell (normal components of the velocity gradient):
// the servo rule that sets the rates of stress-controlled axes, and the affine map of
// positions and cell lengths over one step.
#include <array>

#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/particles.hpp"

namespace grainlab::engine {

// Diagonal of the velocity gradient L (1/s; negative = shortening) for this step, from the
// loading and the stress and axis stiffness of the previous step (stress_sum = V sigma).
Vec3 cell_velocity_gradient(const boundary::CellLoading& loading,
                            const std::array<double, 9>& stress_sum,
                            const Vec3& axis_stiffness_sum, double volume, double time_step);

// Maps positions affinely, x_a -> o_a + (x_a - o_a)(1 + L_a dt), and stretches the cell;
// returns the stretch factors 1 + L_a dt.
Vec3 deform_cell(ParticleStore& particles, boundary::PeriodicBox& box,
                 const Vec3& velocity_gradient, double time_step);

}  // namespace grainlab::engine
