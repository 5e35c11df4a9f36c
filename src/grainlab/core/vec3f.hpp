#pragma once
// A 3-vector of floats for sums that are only ever read in terms of second order (the
// contact dashpots' Δt² correction, engine/dissipative_forces.hpp): half the storage of a
// Vec3, added to in single precision, read back as a Vec3.
#include "grainlab/core/vec3.hpp"

namespace grainlab {

struct Vec3f {
    float x = 0.0f, y = 0.0f, z = 0.0f;

    Vec3f& operator+=(const Vec3& o) {
        x += static_cast<float>(o.x);
        y += static_cast<float>(o.y);
        z += static_cast<float>(o.z);
        return *this;
    }
    Vec3f& operator-=(const Vec3& o) {
        x -= static_cast<float>(o.x);
        y -= static_cast<float>(o.y);
        z -= static_cast<float>(o.z);
        return *this;
    }
    Vec3f& operator+=(const Vec3f& o) {
        x += o.x;
        y += o.y;
        z += o.z;
        return *this;
    }
    Vec3f& operator-=(const Vec3f& o) {
        x -= o.x;
        y -= o.y;
        z -= o.z;
        return *this;
    }
    explicit operator Vec3() const { return {double(x), double(y), double(z)}; }
};

}  // namespace grainlab
