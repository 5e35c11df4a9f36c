#pragma once
// Choosing the particles to remove from a sample (engine: Simulation::remove_particles):
// a fraction drawn at random, deterministic for a seed, or the smallest first (paper 003's
// "sugar substitution" dissolves a chosen population of grains), or those outside a region.
#include <cstdint>
#include <vector>

#include "grainlab/core/particles.hpp"

namespace grainlab::prep {

// round(fraction x N) particles; throws InputError unless 0 <= fraction <= 1. The
// selections below take a count and throw InputError if the sample has fewer particles.
std::size_t selection_count(std::size_t particles, double fraction);

// Ids of `count` particles drawn at random: a partial Fisher-Yates shuffle of the ids in
// ascending order driven by RandomStream(seed), so the choice depends only on the ids, the
// count and the seed (not on the storage order).
std::vector<ParticleId> random_particle_ids(const ParticleStore& particles, std::size_t count,
                                            std::uint64_t seed);

// Ids of the `count` smallest particles (ties by ascending id).
std::vector<ParticleId> smallest_particle_ids(const ParticleStore& particles, std::size_t count);

// Ids of the particles whose centres lie outside the box [lo, hi] (its faces inside; in 2D
// its z range ignored): the grains a pluviation threw past the mold, ascending.
std::vector<ParticleId> particle_ids_outside(const ParticleStore& particles, const Vec3& lo,
                                             const Vec3& hi);

}  // namespace grainlab::prep
