#include "grainlab/engine/cell_deformation.hpp"

namespace grainlab::engine {

boundary::VelocityGradient cell_velocity_gradient(const boundary::CellLoading& loading,
                                                  const std::array<double, 9>& stress_sum,
                                                  const Vec3& axis_stiffness_sum, double volume,
                                                  double time_step) {
    boundary::VelocityGradient gradient;
    for (int a = 0; a < 3; ++a) {
        const boundary::AxisLoading& axis = loading.axes[a];
        double compression_rate = 0.0;
        if (axis.mode == boundary::AxisControl::strain_rate) compression_rate = axis.strain_rate;
        if (axis.mode == boundary::AxisControl::stress)
            compression_rate = boundary::servo_strain_rate(
                stress_sum[4 * a] / volume, axis.target_stress, axis_stiffness_sum[a] / volume,
                time_step, loading);
        gradient.normal[a] = -compression_rate;
    }
    gradient.shear = loading.shear_rate;  // engineering shear rates: L_xy = d(gamma_xy)/dt
    for (int k = 0; k < 3; ++k) {
        if (!loading.shear_servo[k]) continue;
        const boundary::ShearPlane& plane = boundary::shear_planes[k];
        const int a = plane.first_axis, b = plane.second_axis;
        const double shear_stress = 0.5 * (stress_sum[3 * a + b] + stress_sum[3 * b + a]) / volume;
        gradient.shear[k] = boundary::servo_shear_rate(
            shear_stress, loading.target_shear_stress[k], axis_stiffness_sum[a] / volume,
            axis_stiffness_sum[b] / volume, time_step, loading);
    }
    return gradient;
}

Vec3 deform_cell(ParticleStore& particles, boundary::PeriodicBox& box,
                 const boundary::VelocityGradient& velocity_gradient, double time_step) {
    Vec3 factor;
    for (int a = 0; a < 3; ++a) factor[a] = 1.0 + velocity_gradient.normal[a] * time_step;
    const Vec3 o = box.origin;
    const Vec3 g = velocity_gradient.shear * time_step;  // L_xy dt, L_xz dt, L_yz dt
    if (!velocity_gradient.has_shear()) {
        for (Vec3& x : particles.position)
            for (int a = 0; a < 3; ++a) x[a] = o[a] + (x[a] - o[a]) * factor[a];
    } else {
        for (Vec3& x : particles.position) {
            const Vec3 r = x - o;
            x = o + Vec3{r.x * factor.x + g.x * r.y + g.y * r.z, r.y * factor.y + g.z * r.z,
                         r.z * factor.z};
        }
    }
    // (I + L dt) H, both upper triangular; the right-hand sides use the old H.
    const Vec3 l = box.length, t = box.tilt;  // t = (xy, xz, yz)
    box.tilt = {factor.x * t.x + g.x * l.y,                    // xy
                factor.x * t.y + g.x * t.z + g.y * l.z,        // xz
                factor.y * t.z + g.z * l.z};                   // yz
    for (int a = 0; a < 3; ++a) box.length[a] *= factor[a];
    return factor;
}

}  // namespace grainlab::engine
