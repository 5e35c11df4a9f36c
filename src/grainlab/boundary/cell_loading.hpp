#pragma once
// Loading of a deformable periodic cell: each normal axis is held fixed, driven at a
// prescribed strain rate, or servo-controlled to a target stress (paper 002: sigma_x =
// sigma_y = p0 held while eps_z is driven at a constant rate). The cell deforms
// homogeneously: positions follow the affine field of the velocity gradient and contact
// relative velocities include its affine part. The shear components of the velocity
// gradient (upper triangle, velocity_gradient.hpp) are strain-rate controlled: simple shear
// at the engineering rate d(gamma_xy)/dt = L_xy, and likewise for xz and yz; or, to hold a
// shear stress (zero in an isotropic consolidation), servo-controlled.
#include <array>

#include "grainlab/boundary/servo_rule.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

enum class AxisControl { fixed, strain_rate, stress };

struct AxisLoading {
    AxisControl mode = AxisControl::fixed;
    double strain_rate = 0.0;    // 1/s, compression positive (strain_rate mode)
    double target_stress = 0.0;  // Pa, compression positive (stress mode)
};

struct CellLoading {
    std::array<AxisLoading, 3> axes{};
    Vec3 shear_rate;  // L_xy, L_xz, L_yz (1/s), where not servo-controlled
    // Shear planes xy, xz, yz whose rate the servo sets to hold target_shear_stress (Pa, the
    // symmetric Love-Weber s_xy, s_xz, s_yz, compression-positive convention).
    std::array<bool, 3> shear_servo{};
    Vec3 target_shear_stress;
    // Servo rule: rate = relaxation (sigma - target) / (E dt), with E the axis stiffness of
    // the contact network (1/V) sum k n_a^2 l_a^2; capped at max_strain_rate.
    double servo_relaxation = 0.2;
    double max_strain_rate = 1.0;  // 1/s
    // max_strain_rate = "auto": set from an inertia number by the stage that loads the cell
    // (lab/automatic_speeds.hpp).
    bool automatic_max_strain_rate = false;

    bool deforms() const {
        for (const auto& a : axes)
            if (a.mode != AxisControl::fixed) return true;
        return shear_rate != Vec3{} || shear_servo[0] || shear_servo[1] || shear_servo[2];
    }
};

// Rate of one stress-controlled axis (compression-positive strain rate).
inline double servo_strain_rate(double stress, double target, double axis_stiffness,
                                double time_step, const CellLoading& loading) {
    // Too little stress: compress (positive rate); too much: expand.
    if (!(axis_stiffness > 0.0)) return stress < target ? loading.max_strain_rate : 0.0;
    return servo_rate(target - stress, axis_stiffness, time_step, loading.servo_relaxation,
                      loading.max_strain_rate);
}

// Engineering shear rate of a servo-controlled plane. A positive rate L_xy lowers s_xy at
// the rate G L_xy (compression-positive stress), so rate = relaxation (s - target) / (G dt),
// capped at max_strain_rate. G is the normal contacts' shear stiffness of an isotropic
// fabric, a third of the mean axis stiffness of the plane's two axes (<n_x^2 n_y^2> = 1/15
// against <n_x^4> = 1/5): the tangential springs only stiffen the response, so the servo
// never relaxes faster than `servo_relaxation`.
inline double servo_shear_rate(double shear_stress, double target, double first_axis_stiffness,
                               double second_axis_stiffness, double time_step,
                               const CellLoading& loading) {
    const double stiffness = (first_axis_stiffness + second_axis_stiffness) / 6.0;
    if (!(stiffness > 0.0)) return 0.0;  // no contact network: nothing to relax
    return servo_rate(shear_stress - target, stiffness, time_step, loading.servo_relaxation,
                      loading.max_strain_rate);
}

}  // namespace grainlab::boundary
