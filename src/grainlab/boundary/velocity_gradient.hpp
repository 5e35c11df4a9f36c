#pragma once
// The velocity gradient L of a homogeneously deforming periodic cell (1/s), v = L (x - o),
// restricted to the upper triangle: L_xy = dv_x/dy, L_xz, L_yz and the diagonal. A lower
// entry would rotate the cell out of the upper-triangular shape (periodic_box.hpp); simple
// shear in any plane is the upper entry of that plane.
#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

// The shear components in the order of VelocityGradient::shear: the entry L_ab (a < b), its
// scenario key, the lower key a user might write for the same plane, and the two axes the
// plane joins (both must be periodic).
struct ShearPlane {
    const char* name;        // "xy": L_xy = dv_x/dy
    const char* lower_name;  // "yx"
    int first_axis, second_axis;
};
inline constexpr ShearPlane shear_planes[3] = {
    {"xy", "yx", 0, 1}, {"xz", "zx", 0, 2}, {"yz", "zy", 1, 2}};

struct VelocityGradient {
    Vec3 normal;  // L_xx, L_yy, L_zz (negative = shortening)
    Vec3 shear;   // L_xy, L_xz, L_yz

    bool has_shear() const { return shear != Vec3{}; }

    // L r with the diagonal alone: the affine velocity of a cell without shear.
    Vec3 normal_velocity(const Vec3& r) const {
        return {normal.x * r.x, normal.y * r.y, normal.z * r.z};
    }
    // L r, the full upper-triangular product.
    Vec3 velocity(const Vec3& r) const {
        return {normal.x * r.x + shear.x * r.y + shear.y * r.z, normal.y * r.y + shear.z * r.z,
                normal.z * r.z};
    }

    // The gradient that gives a step's affine displacement from the positions at its end.
    // A step maps every branch l -> M l, M = I + L dt (engine/cell_deformation.hpp), so a
    // branch that is l at the end of the step moved by L dt M^-1 l, not by L dt l. The two
    // differ by L^2 dt^2 l per step, which sums to an energy error of order L dt of the work
    // (first order in dt; none in simple shear, where L^2 = 0). The contacts take their
    // affine displacement from L M^-1 and the cell books its work with it, so both see the
    // step's exact displacement (docs/theory/energy-ledger.md). L and M commute, and both
    // are upper triangular, so the result is too.
    VelocityGradient at_step_end(double dt) const {
        const Vec3 m{1.0 + normal.x * dt, 1.0 + normal.y * dt, 1.0 + normal.z * dt};
        const Vec3 g = shear * dt;
        // M^-1 of the upper-triangular M = [[mx, gxy, gxz], [0, my, gyz], [0, 0, mz]].
        const double inv_xy = -g.x / (m.x * m.y), inv_yz = -g.z / (m.y * m.z);
        const double inv_xz = (g.x * g.z - g.y * m.y) / (m.x * m.y * m.z);
        return {{normal.x / m.x, normal.y / m.y, normal.z / m.z},
                {normal.x * inv_xy + shear.x / m.y,                      // xy
                 normal.x * inv_xz + shear.x * inv_yz + shear.y / m.z,   // xz
                 normal.y * inv_yz + shear.z / m.z}};                    // yz
    }
};

}  // namespace grainlab::boundary
