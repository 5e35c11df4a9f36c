#pragma once
// Test configurations built on a jittered cubic lattice inside a periodic box: a dense,
// slightly overlapping packing (spacing below the diameter) or a dilute gas (spacing above).
#include <cstdint>
#include <random>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/particles.hpp"

namespace grainlab::testing {

struct LatticeSpec {
    int cells_per_side = 10;
    double radius = 1e-3;
    double radius_spread = 0.1;   // radii uniform in radius (1 +- spread)
    double spacing_ratio = 1.9;   // lattice spacing / mean radius
    double jitter_ratio = 0.02;   // position jitter / mean radius
    double speed = 0.0;           // random velocity components in [-speed, speed]
    double density = 2650.0;
    std::uint64_t seed = 7;
};

struct LatticeSample {
    ParticleStore particles;
    boundary::PeriodicBox box;
};

inline LatticeSample lattice_sample(const LatticeSpec& s) {
    std::mt19937_64 rng(s.seed);
    auto uniform = [&rng](double lo, double hi) {
        return lo + (hi - lo) * (double(rng() >> 11) * 0x1.0p-53);
    };
    LatticeSample out;
    const double a = s.spacing_ratio * s.radius;
    const double side = a * s.cells_per_side;
    out.box.origin = {0, 0, 0};
    out.box.length = {side, side, side};
    for (int k = 0; k < s.cells_per_side; ++k)
        for (int j = 0; j < s.cells_per_side; ++j)
            for (int i = 0; i < s.cells_per_side; ++i) {
                const double jitter = s.jitter_ratio * s.radius;
                const Vec3 x{(i + 0.5) * a + uniform(-jitter, jitter),
                             (j + 0.5) * a + uniform(-jitter, jitter),
                             (k + 0.5) * a + uniform(-jitter, jitter)};
                const double r = s.radius * uniform(1.0 - s.radius_spread, 1.0 + s.radius_spread);
                const Vec3 v{uniform(-s.speed, s.speed), uniform(-s.speed, s.speed),
                             uniform(-s.speed, s.speed)};
                out.particles.add_sphere(x, r, s.density, 0, v);
            }
    return out;
}

}  // namespace grainlab::testing
