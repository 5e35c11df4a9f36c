#pragma once
// Shared pieces of the property tests: a portable random source, random rotations, and the
// relative comparisons the tests state their tolerances with.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>

#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::testing {

// Uniform doubles from a fixed engine, written out so that the sequence does not depend on
// the standard library's distribution implementation (std::uniform_real_distribution is
// implementation-defined).
class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}

    double uniform(double lo = 0.0, double hi = 1.0) {
        return lo + (hi - lo) * (double(engine_() >> 11) * 0x1.0p-53);
    }
    // Uniform on the unit sphere (Marsaglia 1972).
    Vec3 direction() {
        for (;;) {
            const double a = uniform(-1.0, 1.0), b = uniform(-1.0, 1.0);
            const double s = a * a + b * b;
            if (s >= 1.0 || s == 0.0) continue;
            const double root = 2.0 * std::sqrt(1.0 - s);
            return {a * root, b * root, 1.0 - 2.0 * s};
        }
    }
    Vec3 in_cube(double half_side) {
        return {uniform(-half_side, half_side), uniform(-half_side, half_side),
                uniform(-half_side, half_side)};
    }
    std::size_t index(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
    std::mt19937_64& engine() { return engine_; }

  private:
    std::mt19937_64 engine_;
};

// A proper rotation (det +1), built from a random unit quaternion so that it is uniform on
// SO(3) and far from the identity in general.
struct Rotation {
    double m[3][3];

    static Rotation random(Random& rng) {
        double q[4];
        double n2 = 0.0;
        do {
            n2 = 0.0;
            for (double& c : q) {
                c = rng.uniform(-1.0, 1.0);
                n2 += c * c;
            }
        } while (n2 > 1.0 || n2 < 1e-6);
        const double s = 1.0 / std::sqrt(n2);
        const double w = q[0] * s, x = q[1] * s, y = q[2] * s, z = q[3] * s;
        return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                 {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                 {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
    }

    Vec3 operator()(const Vec3& v) const {
        return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
                m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
    }
};

// A plane wall built member by member, so that tests do not depend on the order or number
// of PlaneWall's fields (servo settings and the like keep their defaults). The normal is
// normalised here.
inline boundary::PlaneWall plane_wall(std::string name, const Vec3& point, const Vec3& normal,
                                      const Vec3& velocity = {},
                                      contact::MaterialIndex material = 0) {
    boundary::PlaneWall w;
    w.name = std::move(name);
    w.point = point;
    w.normal = normal * (1.0 / norm(normal));
    w.velocity = velocity;
    w.material = material;
    return w;
}

// |a - b| / scale, the form every comparison below is stated in.
inline double relative_difference(double a, double b, double scale) {
    return std::abs(a - b) / scale;
}
inline double relative_difference(const Vec3& a, const Vec3& b, double scale) {
    return norm(a - b) / scale;
}

}  // namespace grainlab::testing
