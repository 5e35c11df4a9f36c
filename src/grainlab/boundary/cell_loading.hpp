#pragma once
// Loading of a deformable periodic cell: each normal axis is held fixed, driven at a
// prescribed strain rate, or servo-controlled to a target stress (paper 002: sigma_x =
// sigma_y = p0 held while eps_z is driven at a constant rate). The cell deforms
// homogeneously: positions follow the affine field of the velocity gradient and contact
// relative velocities include its affine part. The shear components of the velocity
// gradient (upper triangle, velocity_gradient.hpp) are strain-rate controlled: simple shear
// at the engineering rate d(gamma_xy)/dt = L_xy, and likewise for xz and yz.
#include <array>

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
    Vec3 shear_rate;  // L_xy, L_xz, L_yz (1/s)
    // Servo rule: rate = relaxation (sigma - target) / (E dt), with E the axis stiffness of
    // the contact network (1/V) sum k n_a^2 l_a^2; capped at max_strain_rate.
    double servo_relaxation = 0.2;
    double max_strain_rate = 1.0;  // 1/s

    bool deforms() const {
        for (const auto& a : axes)
            if (a.mode != AxisControl::fixed) return true;
        return shear_rate != Vec3{};
    }
};

// Rate of one stress-controlled axis (compression-positive strain rate).
inline double servo_strain_rate(double stress, double target, double axis_stiffness,
                                double time_step, const CellLoading& loading) {
    // Too little stress: compress (positive rate); too much: expand.
    if (!(axis_stiffness > 0.0)) return stress < target ? loading.max_strain_rate : 0.0;
    double rate = loading.servo_relaxation * (target - stress) / (axis_stiffness * time_step);
    if (rate > loading.max_strain_rate) rate = loading.max_strain_rate;
    if (rate < -loading.max_strain_rate) rate = -loading.max_strain_rate;
    return rate;
}

}  // namespace grainlab::boundary
