#include "grainlab/engine/integrator.hpp"

namespace grainlab::engine {

void half_kick(ParticleStore& p, double time_step, const Vec3& gravity,
               const DampingSettings& damping, energy::EnergyLedger& ledger) {
    const double h = 0.5 * time_step;
    const bool local = damping.local_coefficient > 0.0;
    const bool viscous = damping.viscous_rate > 0.0;
    double gravity_work = 0.0, local_work = 0.0, viscous_work = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double m = p.mass[i], inertia = p.inertia[i];
        Vec3 force = p.force[i], torque = p.torque[i];
        Vec3 local_f{}, local_t{}, viscous_f{}, viscous_t{};
        if (local) {
            local_f = local_damping_force(force, p.velocity[i], damping.local_coefficient);
            local_t = local_damping_force(torque, p.angular_velocity[i], damping.local_coefficient);
        }
        if (viscous) {
            viscous_f = p.velocity[i] * (-damping.viscous_rate * m);
            viscous_t = p.angular_velocity[i] * (-damping.viscous_rate * inertia);
        }
        force += local_f + viscous_f;
        torque += local_t + viscous_t;
        const Vec3 v_mid = p.velocity[i] + force * (0.5 * h / m);
        const Vec3 w_mid = p.angular_velocity[i] + torque * (0.5 * h / inertia);
        gravity_work += m * dot(gravity, v_mid);
        local_work += dot(local_f, v_mid) + dot(local_t, w_mid);
        viscous_work += dot(viscous_f, v_mid) + dot(viscous_t, w_mid);
        p.velocity[i] += force * (h / m);
        p.angular_velocity[i] += torque * (h / inertia);
    }
    ledger.W_gravity += h * gravity_work;
    ledger.E_damp_local -= h * local_work;
    ledger.E_damp_viscous -= h * viscous_work;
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
