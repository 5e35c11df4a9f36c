#include "grainlab/engine/integrator.hpp"

namespace grainlab::engine {

namespace {
// Work of one dissipative part during a half kick (before multiplying by h).
double part_work(const ForceTorque& part, std::size_t i, const Vec3& v_mid, const Vec3& w_mid) {
    return dot(part.force[i], v_mid) + dot(part.torque[i], w_mid);
}
}  // namespace

void half_kick(ParticleStore& p, double time_step, const Vec3& gravity,
               const DissipativeForces& dissipative, energy::EnergyLedger& ledger) {
    const double h = 0.5 * time_step;
    const bool local = dissipative.local.enabled(), viscous = dissipative.viscous.enabled(),
               dashpot = dissipative.dashpot.enabled();
    double gravity_work = 0.0, local_work = 0.0, viscous_work = 0.0, dashpot_work = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double m = p.mass[i], inertia = p.inertia[i];
        const Vec3 v_mid = p.velocity[i] + p.force[i] * (0.5 * h / m);
        const Vec3 w_mid = p.angular_velocity[i] + p.torque[i] * (0.5 * h / inertia);
        gravity_work += m * dot(gravity, v_mid);
        if (local) local_work += part_work(dissipative.local, i, v_mid, w_mid);
        if (viscous) viscous_work += part_work(dissipative.viscous, i, v_mid, w_mid);
        if (dashpot) dashpot_work += part_work(dissipative.dashpot, i, v_mid, w_mid);
        p.velocity[i] += p.force[i] * (h / m);
        p.angular_velocity[i] += p.torque[i] * (h / inertia);
    }
    ledger.W_gravity += h * gravity_work;
    ledger.E_damp_local -= h * local_work;
    ledger.E_damp_viscous -= h * viscous_work;
    ledger.E_damp_contact -= h * dashpot_work;
}

void drift(ParticleStore& p, double time_step) {
    for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += p.velocity[i] * time_step;
}

void update_kinetic_energy(const ParticleStore& p, energy::EnergyLedger& ledger) {
    double translational = 0.0, rotational = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        translational += p.mass[i] * norm2(p.velocity[i]);
        rotational += p.inertia[i] * norm2(p.angular_velocity[i]);
    }
    ledger.E_kin_t = 0.5 * translational;  // eq 27
    ledger.E_kin_r = 0.5 * rotational;     // eq 28
}

}  // namespace grainlab::engine
