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
};

}  // namespace grainlab::boundary
