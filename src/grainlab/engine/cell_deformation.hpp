#pragma once
// Homogeneous deformation of a periodic cell by an upper-triangular velocity gradient: the
// servo rule that sets the rates of stress-controlled axes, and the affine map of positions
// and of the cell's shape over one step.
#include <array>

#include "grainlab/boundary/cell_loading.hpp"
#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/velocity_gradient.hpp"
#include "grainlab/core/particles.hpp"

namespace grainlab::engine {

// The velocity gradient L (1/s; negative normal rates = shortening) for this step, from the
// loading and the stress and axis stiffness of the previous step (stress_sum = V sigma).
boundary::VelocityGradient cell_velocity_gradient(const boundary::CellLoading& loading,
                                                  const std::array<double, 9>& stress_sum,
                                                  const Vec3& axis_stiffness_sum, double volume,
                                                  double time_step);

// Maps positions affinely, x -> o + (I + L dt)(x - o), and the cell's edges alike,
// H -> (I + L dt) H (periodic_box.hpp); returns the stretch factors 1 + L_aa dt.
Vec3 deform_cell(ParticleStore& particles, boundary::PeriodicBox& box,
                 const boundary::VelocityGradient& velocity_gradient, double time_step);

}  // namespace grainlab::engine
