#pragma once
// Velocity Verlet for translation and rotation of spheres (isotropic inertia, so no
// gyroscopic term), split into two half kicks around one drift.
//
// Energy booking. A half kick v -> v + h F/m (h = dt/2) changes the kinetic energy by
// exactly h F . v_mid, v_mid = v + h F/(2m). F is the sum of contact, gravity and
// dissipative forces, so booking h F_part . v_mid for gravity and for each dissipative part
// makes those terms add up to the kinetic energy change to round-off (the contact dashpots'
// share is split in two parts, see dissipative_forces.hpp). The force of step n,
// dissipative parts included, acts unchanged in the half kicks on either side of it; then
// its kick work is F_n . (x_{n+1} - x_{n-1}) / 2, the same central sum as the trapezoidal
// work the contacts book, and the ledger closes to the discretisation error of the elastic
// forces alone.
#include "grainlab/core/particles.hpp"
#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/engine/kick_pieces.hpp"

namespace grainlab::engine {

// What a half kick also does to each particle right after kicking it, in the same pass over
// the arrays: the drift x += v dt that follows the first half kick, or the kinetic energy
// after the second (the terms of update_kinetic_energy, summed in the kick's pieces).
// drift_and_restart_forces also starts the particle's next force sums where the force
// evaluation would (weight m g, no torque, no dashpot sums): the first half kick is the last
// reader of the step's forces, so the evaluation then needs no pass of its own over them.
// Only for a step that keeps every radius (the weight is that of the mass before growth).
enum class AfterKick { drift, drift_and_restart_forces, kinetic_energy };

// Where particle i's force sums start before the force evaluation adds to them: its weight
// m g, no torque, no dashpot force or moment. Written by Simulation::compute_forces, or by
// the first half kick with AfterKick::drift_and_restart_forces.
inline void start_force_sums(ParticleStore& p, std::size_t i, double mass, const Vec3& gravity,
                             DashpotSums* dashpots) {
    p.force[i] = gravity * mass;
    p.torque[i] = {};
    if (dashpots) dashpots->force[i] = dashpots->torque[i] = {};
}

// Kicks this rank's particles of `pieces` (kick_pieces.hpp), the others' left as they are;
// the sums booked in the ledger are every rank's. Counts itself in
// dissipative.dashpot.kicks_since_forces.
void half_kick(ParticleStore& particles, double time_step, const Vec3& gravity,
               DissipativeForces& dissipative, energy::EnergyLedger& ledger, AfterKick after,
               const KickPieces& pieces, const parallel::RankTeam& team);

void update_kinetic_energy(const ParticleStore& particles, energy::EnergyLedger& ledger);

}  // namespace grainlab::engine
