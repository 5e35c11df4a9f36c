#pragma once
// Radius growth (papers 000 and 001: particles inserted at a reduced size are expanded to
// full size quasi-statically). Each particle grows towards its own target radius at a
// common relative rate g, in the drift of every step,
//   r <- min(r_target, r (1 + g dt)),
// and stops there (bit for bit at its target). Mass and moment of inertia follow at constant
// density: with s = r_new / r, m <- m s^3 and I <- I s^5.
//
// Energy (docs/theory/sample-preparation.md, "Radius growth"). Growth changes the strain
// energy of the contacts without any boundary work, and the kinetic energy by changing the
// mass at constant velocity. Both are booked in EnergyLedger::W_growth:
//   - the strain work sum_i (S_i,n + S_i,n+1)/2 dr_i, with S_i = dE_sn/dr_i at fixed centres
//     (engine/growth_force.hpp) from the force evaluations before and after the increment
//     dr_i: the trapezoidal rule, second order like the kicks' work of the contact forces;
//   - the kinetic energy change 1/2 dm |v|^2 + 1/2 dI |w|^2 at the half-step velocities the
//     drift uses, exact (the half kicks before and after use the old and the new mass).
//
// Time step: a sphere's Rayleigh time grows as r and sqrt(m/k) as r^(3/2), so a step the
// particles ran with at r_start stays stable at any radius between r_start and the target;
// below r_start it might not, so no target lies below the present radius and no shrinking
// goes below r_start.
#include <algorithm>
#include <span>
#include <vector>

#include "grainlab/core/particles.hpp"
#include "grainlab/energy/energy_ledger.hpp"

namespace grainlab::engine {

class RadiusGrowth {
public:
    // Grows the particles towards their targets, target_by_id[id] for the particle of that
    // id (none below its present radius), at the relative rate `rate` (1/s, > 0). Throws
    // InputError.
    void start(const ParticleStore& particles, std::span<const double> target_by_id,
               double rate);
    void stop();
    // Changes the relative rate (1/s, any sign, finite) from the next step on: a servo's
    // output. A negative rate shrinks the particles back towards their radius at start().
    void set_rate(double rate);

    double rate() const { return rate_; }
    // The next step may change a radius: some particle is below its target (rate > 0) or
    // above its starting radius (rate < 0).
    bool growing() const { return growing_; }
    // The force evaluation must fill the growth force (dE_sn/dr): a step grows or just grew.
    bool needs_growth_force() const { return growing_ || grew_; }
    double target_radius(ParticleId id) const { return target_by_id_[id]; }
    double start_radius(ParticleId id) const { return start_by_id_[id]; }

    // One step's growth, in the drift: updates radii, masses and inertias, books the kinetic
    // energy change and the first half of the strain work (with `growth_force`, the S_i of
    // the last force evaluation, same storage order) into `ledger`.
    void grow(ParticleStore& particles, double time_step, std::span<const double> growth_force,
              energy::EnergyLedger& ledger);
    // After the force evaluation of the step: books the second half with its S_i (storage
    // order of that evaluation).
    void book_strain_work(const ParticleStore& particles, std::span<const double> growth_force,
                          energy::EnergyLedger& ledger) const;

    // The radius increments by storage index: of the drift that just ended (`last`) and of
    // the coming one at the present rate (`next`); both empty while no radius changes.
    void increments(const ParticleStore& particles, double time_step, std::vector<double>& last,
                    std::vector<double>& next) const;

    // The largest radius increase since the last neighbour-list build (skin criterion).
    double growth_since_build() const { return since_build_; }
    void mark_built() { since_build_ = 0.0; }

    // Whether the per-id arrays hold every id of `particles` (they are empty before the
    // first growth): a check of a restored state.
    bool covers(const ParticleStore& particles) const {
        const std::size_t n = target_by_id_.size();
        if (start_by_id_.size() != n || increment_by_id_.size() != n) return false;
        if (n == 0) return !growing_;
        return std::all_of(particles.id.begin(), particles.id.end(),
                           [n](ParticleId id) { return id < n; });
    }

    template <class Io>
    void transfer_state(Io& io) {
        io(rate_);
        io(growing_);
        io(grew_);
        io(since_build_);
        io(target_by_id_);
        io(start_by_id_);
        io(increment_by_id_);
    }

private:
    // Radius r of particle `id` after a drift that multiplies it by `factor`, kept between its
    // start and its target.
    double grown_radius(ParticleId id, double r, double factor) const {
        return std::min(target_by_id_[id], std::max(start_by_id_[id], r * factor));
    }

    double rate_ = 0.0;
    bool growing_ = false;
    bool grew_ = false;           // the last grow() changed a radius
    double since_build_ = 0.0;    // sum of the steps' largest increments since the last build
    // By particle id, so that they survive the spatial re-sort of the particles.
    std::vector<double> target_by_id_;
    std::vector<double> start_by_id_;      // radii at start(): the floor of shrinking
    std::vector<double> increment_by_id_;  // dr of the last grow()
};

}  // namespace grainlab::engine
