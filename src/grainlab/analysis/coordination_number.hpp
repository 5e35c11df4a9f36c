#pragma once
// Coordination numbers from the number of interparticle contacts of each particle
// (paper 002, Fig 4):
//
//     Z  = 2 N_c / N_p
//     Z_m = (2 N_c - N_1) / (N_p - N_0 - N_1)      (Thornton 2000)
//
// N_0 and N_1 are the particles with no contact and with exactly one: the mechanical
// coordination number leaves out particles with fewer than two contacts, which carry no
// stable load, together with the single contacts they hold. Counts are of particle-particle
// contacts only (each contact counted once at each of its two particles); wall contacts
// would break Z = 2 N_c / N_p.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace grainlab::analysis {

struct CoordinationNumbers {
    double coordination = 0.0;             // Z; 0 without particles
    double mechanical_coordination = 0.0;  // Z_m; 0 when no particle has two contacts
    std::size_t contacts = 0;              // N_c
    std::size_t particles = 0;             // N_p
    std::size_t without_contact = 0;       // N_0
    std::size_t with_one_contact = 0;      // N_1
};

// Throws std::invalid_argument when the counts add up to an odd number.
CoordinationNumbers coordination_numbers(std::span<const std::uint32_t> contacts_per_particle);

// Contact counts per particle from the (i, j) particle indices of each contact.
std::vector<std::uint32_t> contacts_per_particle(
    std::span<const std::pair<std::size_t, std::size_t>> contact_pairs, std::size_t particle_count);

}  // namespace grainlab::analysis
