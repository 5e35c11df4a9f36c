#pragma once
// A random assembly of a wide grading for the neighbour-search benchmark: radii from r_min
// to ratio x r_min (number density proportional to r^-4.5, so that the fines, half of the
// solid volume, fill the voids of the coarse grains), the largest exactly ratio x r_min,
// placed largest first by random sequential
// addition in a periodic box; ratio = 1 gives the narrow reference (radii uniform within
// +-10%, as in the peers' packing). The gas is then compressed isotropically by the
// periodic cell's stress servo (with local damping) to a dense, loaded packing.
#include <cstdint>
#include <optional>

#include "dense_packing.hpp"

namespace grainlab::bench {

struct GradedAssemblySpec {
    std::size_t particles = 20000;
    double size_ratio = 20.0;         // r_max / r_min
    double smallest_radius = 0.1e-3;  // m
    double solid_fraction = 0.36;     // of the gas
    double pressure = 1e6;            // Pa, target of the compression (the peers' packing)
    double strain_per_step = 1e-4;    // largest cell strain per step while compressing
    long compression_steps = 10000;
    double local_damping = 0.7;         // Cundall coefficient while compressing
    double viscous_damping_rate = 0.0;  // 1/s, F = -rate m v while compressing
    std::uint64_t seed = 1;
    std::optional<double> time_step;  // s; default 0.2 of the smallest sphere's estimate
};

// A DensePacking (the given material, no gravity, at rest) whose time step is spec.time_step
// or else 0.2 of the stability estimate of its smallest sphere; untimed and timed steps are
// left to the caller.
DensePacking graded_assembly(const GradedAssemblySpec& spec, const contact::Material& material,
                             double skin);

// A dense periodic packing of `particles` spheres of the same kind as the peers' `reference`
// packing (../shared/bench/peers/gen_packing.lmp): radii uniform within +-10% of the
// reference's mid radius, a random gas compressed frictionless to 1 MPa under viscous
// damping, with the reference's material, time step, skin, gravity and step counts.
// Deterministic for a given seed; 20,000 steps, a few seconds for 1,000 spheres. Throws
// InputError when the random gas could not hold all the spheres.
DensePacking peer_like_packing(std::size_t particles, const DensePacking& reference,
                               std::uint64_t seed = 1);

}  // namespace grainlab::bench
