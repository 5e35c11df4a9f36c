#pragma once
// Sample strains from the boundary motion, compression positive. Normal strains are natural
// (logarithmic) strains accumulated from the increments, eps_a = -sum ln(1 + L_a dt) =
// ln(l_0 / l); volumetric and triaxial shear strains follow paper 002 eqs 8-9 in total
// form with the usual eps_v = eps_x + eps_y + eps_z (eq 9 prints a factor 1/3 that would
// break the work-conjugacy of eqs 5-7; p eps_v + q eps_q = sigma : eps needs the sum).
// Shear strains are engineering shear strains accumulated from the shear rates of the
// velocity gradient, gamma_xy = sum (L_xy + L_yx) dt = sum L_xy dt (the cell has no lower
// entries), positive in the sense of the prescribed rate.
#include <cmath>

#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

struct StrainMeasures {
    Vec3 normal;  // eps_x, eps_y, eps_z
    Vec3 shear;   // gamma_xy, gamma_xz, gamma_yz

    void add_stretch(const Vec3& factor) {
        for (int a = 0; a < 3; ++a) normal[a] -= std::log(factor[a]);
    }
    void add_shear(const Vec3& shear_rate, double time_step) { shear += shear_rate * time_step; }
    double volumetric() const { return normal.x + normal.y + normal.z; }
    // Triaxial shear strain with z the axial direction (eq 8). In the plane (`planar`, y the
    // axial direction, docs/theory/two-dimensions.md) eps_q = (eps_y - eps_x) / 2, the
    // conjugate of q = sigma_1 - sigma_2: p' eps_v + q eps_q = sigma : eps there too.
    double deviatoric(bool planar) const {
        if (planar) return 0.5 * (normal.y - normal.x);
        return 2.0 / 3.0 * (normal.z - 0.5 * (normal.x + normal.y));
    }
};

}  // namespace grainlab::boundary
