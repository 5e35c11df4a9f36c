#include "grainlab/engine/cell_deformation.hpp"

namespace grainlab::engine {

Vec3 cell_velocity_gradient(const boundary::CellLoading& loading,
                            const std::array<double, 9>& stress_sum,
                            const Vec3& axis_stiffness_sum, double volume, double time_step) {
    Vec3 gradient;
    for (int a = 0; a < 3; ++a) {
        const boundary::AxisLoading& axis = loading.axes[a];
        double compression_rate = 0.0;
        if (axis.mode == boundary::AxisControl::strain_rate) compression_rate = axis.strain_rate;
        if (axis.mode == boundary::AxisControl::stress)
            compression_rate = boundary::servo_strain_rate(
                stress_sum[4 * a] / volume, axis.target_stress, axis_stiffness_sum[a] / volume,
                time_step, loading);
        gradient[a] = -compression_rate;
    }
    return gradient;
}

Vec3 deform_cell(ParticleStore& particles, boundary::PeriodicBox& box,
                 const Vec3& velocity_gradient, double time_step) {
    Vec3 factor;
    for (int a = 0; a < 3; ++a) factor[a] = 1.0 + velocity_gradient[a] * time_step;
    const Vec3 o = box.origin;
    for (Vec3& x : particles.position)
        for (int a = 0; a < 3; ++a) x[a] = o[a] + (x[a] - o[a]) * factor[a];
    for (int a = 0; a < 3; ++a) box.length[a] *= factor[a];
    return factor;
}

}  // namespace grainlab::engine
