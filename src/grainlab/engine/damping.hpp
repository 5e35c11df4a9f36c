#pragma once
// Body damping applied in the integrator: local non-viscous damping (Cundall 1987, PFC's
// "local damping") and global mass-proportional viscous damping. Contact dashpots belong to
// the contact laws.
#include <cmath>

#include "grainlab/core/vec3.hpp"

namespace grainlab::engine {

struct DampingSettings {
    double local_coefficient = 0.0;   // Cundall coefficient, 0..1
    double viscous_rate = 0.0;        // global viscous damping, 1/s: F = -rate m v
};

// F_d = -local |F| sign(v), component by component.
inline Vec3 local_damping_force(const Vec3& unbalanced, const Vec3& velocity, double coefficient) {
    auto one = [coefficient](double f, double v) {
        return v > 0.0 ? -coefficient * std::abs(f) : (v < 0.0 ? coefficient * std::abs(f) : 0.0);
    };
    return {one(unbalanced.x, velocity.x), one(unbalanced.y, velocity.y),
            one(unbalanced.z, velocity.z)};
}

}  // namespace grainlab::engine
