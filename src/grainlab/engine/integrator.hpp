#pragma once
// Velocity Verlet for translation and rotation of spheres (isotropic inertia, so no
// gyroscopic term). The step is split into two half kicks around one drift.
//
// Energy booking: a half kick v -> v + h F/m changes the kinetic energy by exactly
// h F . v_mid with v_mid = v + h F/(2m) (h = dt/2). F is the sum of the contact, gravity and
// damping forces, so booking h F_part . v_mid for gravity and each damping makes those terms
// add up to the kinetic energy change to round-off; no term is reconstructed afterwards.
#include "grainlab/core/particles.hpp"
#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/engine/damping.hpp"

namespace grainlab::engine {

void half_kick(ParticleStore& particles, double time_step, const Vec3& gravity,
               const DampingSettings& damping, energy::EnergyLedger& ledger);

void drift(ParticleStore& particles, double time_step);

void update_kinetic_energy(const ParticleStore& particles, energy::EnergyLedger& ledger);

}  // namespace grainlab::engine
