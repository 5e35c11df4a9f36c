#include "grainlab/engine/integrator.hpp"

#include <array>

#include "grainlab/engine/fixed_chunk_sum.hpp"

namespace grainlab::engine {

namespace {
// Work of one dissipative part during a half kick (before multiplying by h).
double part_work(const ForceTorque& part, std::size_t i, const Vec3& v_mid, const Vec3& w_mid) {
    return dot(part.force[i], v_mid) + dot(part.torque[i], w_mid);
}
}  // namespace

namespace {
struct KickWork {
    double gravity = 0.0, local = 0.0, viscous = 0.0, dashpot = 0.0;
    KickWork& operator+=(const KickWork& o) {
        gravity += o.gravity;
        local += o.local;
        viscous += o.viscous;
        dashpot += o.dashpot;
        return *this;
    }
};

struct KineticSums {
    double translational = 0.0, rotational = 0.0;
    KineticSums& operator+=(const KineticSums& o) {
        translational += o.translational;
        rotational += o.rotational;
        return *this;
    }
};

void add_kinetic_energy(const ParticleStore& p, std::size_t i, double mass, KineticSums& s) {
    s.translational += mass * norm2(p.velocity[i]);
    s.rotational += p.inertia(i, mass) * norm2(p.angular_velocity[i]);
}

void book_kinetic_energy(const KineticSums& sums, energy::EnergyLedger& ledger) {
    ledger.E_kin_t = 0.5 * sums.translational;  // eq 27
    ledger.E_kin_r = 0.5 * sums.rotational;     // eq 28
}

struct KickSums {
    KickWork work;
    KineticSums kinetic;  // with AfterKick::kinetic_energy only
    KickSums& operator+=(const KickSums& o) {
        work += o.work;
        kinetic += o.kinetic;
        return *this;
    }
};

// The kick, compiled once per combination of active dissipative parts so that a run without
// damping pays no branch or zero product per particle, and per follow-up: the drift or the
// kinetic energy in the same pass over the particles (the same operations in the same order
// as separate loops, each sum in the same fixed chunks: the same bits).
template <bool Local, bool Viscous, bool Dashpot, AfterKick After>
void kick(ParticleStore& p, double time_step, const Vec3& gravity, DissipativeForces& dissipative,
          energy::EnergyLedger& ledger, const KickPieces& pieces, const parallel::RankTeam& team) {
    DashpotSums& dashpot = dissipative.dashpot;
    const double h = 0.5 * time_step;
    const bool ellipses = p.ellipses();
    const KickSums sums = piece_sum<KickSums>(pieces, team, [&](std::size_t i, KickSums& s) {
        KickWork& w = s.work;
        const double m = p.mass(i);
        const double step_per_mass = h / m;
        const double step_per_inertia = h / p.inertia(i, m);
        const Vec3 dv = p.force[i] * step_per_mass, dw = p.torque[i] * step_per_inertia;
        const Vec3 v_mid = p.velocity[i] + dv * 0.5, w_mid = p.angular_velocity[i] + dw * 0.5;
        w.gravity += m * dot(gravity, v_mid);
        if constexpr (Local) w.local += part_work(dissipative.local, i, v_mid, w_mid);
        if constexpr (Viscous) w.viscous += part_work(dissipative.viscous, i, v_mid, w_mid);
        if constexpr (Dashpot)  // the velocity change since the force loop, in units of dv
            w.dashpot += dot(Vec3(dashpot.force[i]), dv) + dot(Vec3(dashpot.torque[i]), dw);
        p.velocity[i] += dv;
        p.angular_velocity[i] += dw;
        if constexpr (After != AfterKick::kinetic_energy) {
            p.position[i] += p.velocity[i] * time_step;
            // An ellipse turns with its spin about z (in the plane, the only one).
            if (ellipses) p.orientation[i] += p.angular_velocity[i].z * time_step;
        }
        if constexpr (After == AfterKick::drift_and_restart_forces)
            start_force_sums(p, i, m, gravity, Dashpot ? &dashpot : nullptr);
        if constexpr (After == AfterKick::kinetic_energy) add_kinetic_energy(p, i, m, s.kinetic);
    });
    const KickWork& work = sums.work;
    ledger.W_gravity += h * work.gravity;
    ledger.E_damp_local -= h * work.local;
    ledger.E_damp_viscous -= h * work.viscous;
    if constexpr (Dashpot) {  // dissipative_forces.hpp: F_d . v_f + (k + 1/2) F_d . dv
        ledger.E_damp_contact -=
            h * (dashpot.power + (dashpot.kicks_since_forces + 0.5) * work.dashpot);
        ++dashpot.kicks_since_forces;
    }
    if constexpr (After == AfterKick::kinetic_energy) book_kinetic_energy(sums.kinetic, ledger);
}

template <AfterKick After>
void kick_with(ParticleStore& p, double time_step, const Vec3& gravity,
               DissipativeForces& dissipative, energy::EnergyLedger& ledger,
               const KickPieces& pieces, const parallel::RankTeam& team) {
    const int active = (dissipative.local.enabled() ? 1 : 0) |
                       (dissipative.viscous.enabled() ? 2 : 0) |
                       (dissipative.dashpot.enabled() ? 4 : 0);
    using Kick = void (*)(ParticleStore&, double, const Vec3&, DissipativeForces&,
                          energy::EnergyLedger&, const KickPieces&, const parallel::RankTeam&);
    static constexpr std::array<Kick, 8> kicks{
        kick<false, false, false, After>, kick<true, false, false, After>,
        kick<false, true, false, After>,  kick<true, true, false, After>,
        kick<false, false, true, After>,  kick<true, false, true, After>,
        kick<false, true, true, After>,   kick<true, true, true, After>};
    kicks[active](p, time_step, gravity, dissipative, ledger, pieces, team);
}
}  // namespace

void half_kick(ParticleStore& p, double time_step, const Vec3& gravity,
               DissipativeForces& dissipative, energy::EnergyLedger& ledger, AfterKick after,
               const KickPieces& pieces, const parallel::RankTeam& team) {
    switch (after) {
        case AfterKick::drift:
            return kick_with<AfterKick::drift>(p, time_step, gravity, dissipative, ledger,
                                               pieces, team);
        case AfterKick::drift_and_restart_forces:
            return kick_with<AfterKick::drift_and_restart_forces>(p, time_step, gravity,
                                                                  dissipative, ledger, pieces,
                                                                  team);
        case AfterKick::kinetic_energy:
            return kick_with<AfterKick::kinetic_energy>(p, time_step, gravity, dissipative,
                                                        ledger, pieces, team);
    }
}

void update_kinetic_energy(const ParticleStore& p, energy::EnergyLedger& ledger) {
    book_kinetic_energy(fixed_chunk_sum<KineticSums>(p.size(),
                                                     [&](std::size_t i, KineticSums& s) {
                                                         add_kinetic_energy(p, i, p.mass(i), s);
                                                     }),
                        ledger);
}

}  // namespace grainlab::engine
