#pragma once
// A random stream that gives the same numbers on every platform for a given seed:
// std::mt19937_64 is specified to the bit, but std::uniform_real_distribution is not, so the
// mapping to [0, 1) and to directions is done here with exact IEEE operations only (no
// trigonometry, whose last bit differs between maths libraries).
#include <cstdint>
#include <random>

#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

class RandomStream {
  public:
    explicit RandomStream(std::uint64_t seed) : engine_(seed) {}

    // Uniform in [0, 1): the top 53 bits of one draw, scaled exactly.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

    // Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    // A unit vector uniform on the sphere, by rejection from the cube [-1, 1)^3.
    Vec3 direction() {
        for (;;) {
            const Vec3 v{2.0 * uniform() - 1.0, 2.0 * uniform() - 1.0, 2.0 * uniform() - 1.0};
            const double n2 = norm2(v);
            if (n2 > 1e-12 && n2 <= 1.0) return v * (1.0 / std::sqrt(n2));
        }
    }

  private:
    std::mt19937_64 engine_;
};

}  // namespace grainlab::prep
