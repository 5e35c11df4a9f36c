#include "grainlab/engine/radius_growth.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "grainlab/core/errors.hpp"

namespace grainlab::engine {

void RadiusGrowth::start(const ParticleStore& p, std::span<const double> target_by_id,
                         double rate) {
    if (!(rate > 0.0) || !std::isfinite(rate))
        throw InputError(fmt::format("growth rate must be positive, found {} 1/s", rate));
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] >= target_by_id.size())
            throw InputError(fmt::format(
                "growth needs a target radius for every particle id: particle {} has none ({} "
                "given)",
                p.id[i], target_by_id.size()));
        const double target = target_by_id[p.id[i]];
        if (!(target >= p.radius[i]) || !std::isfinite(target))
            throw InputError(fmt::format(
                "particle {}: target radius {} m is below its radius {} m; particles can only "
                "grow (a smaller sphere needs a smaller time step)",
                p.id[i], target, p.radius[i]));
    }
    target_by_id_.assign(target_by_id.begin(), target_by_id.end());
    start_by_id_.assign(target_by_id_.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) start_by_id_[p.id[i]] = p.radius[i];
    increment_by_id_.assign(target_by_id_.size(), 0.0);
    growing_ = false;
    for (std::size_t i = 0; i < p.size(); ++i)
        growing_ = growing_ || p.radius[i] < target_by_id_[p.id[i]];
    rate_ = rate;
    grew_ = false;
}

void RadiusGrowth::stop() {
    growing_ = grew_ = false;
    rate_ = 0.0;
}

void RadiusGrowth::set_rate(double rate) {
    if (!std::isfinite(rate))
        throw InputError(fmt::format("growth rate must be finite, found {} 1/s", rate));
    rate_ = rate;
    // Whether some radius can still move this way is known after the next grow(); until
    // then the step must treat the masses as changing.
    growing_ = rate != 0.0 && !target_by_id_.empty();
}

void RadiusGrowth::grow(ParticleStore& p, double time_step, std::span<const double> growth_force,
                        energy::EnergyLedger& ledger) {
    grew_ = false;
    if (!growing_) return;
    const double factor = 1.0 + rate_ * time_step;
    double kinetic = 0.0, strain = 0.0, largest = 0.0;
    bool room = false, changed = false;  // room: a radius can still move in the rate's sense
    for (std::size_t i = 0; i < p.size(); ++i) {
        const ParticleId id = p.id[i];
        const double r = p.radius[i], target = target_by_id_[id], floor = start_by_id_[id];
        const double grown = grown_radius(id, r, factor);
        const double dr = grown - r;
        increment_by_id_[id] = dr;
        room = room || (rate_ > 0.0 ? grown < target : rate_ < 0.0 && grown > floor);
        if (dr == 0.0) continue;
        changed = true;
        const double mass =
            ParticleStore::body_mass(p.material_density[p.material[i]], grown, p.discs);
        const double inertia = ParticleStore::body_inertia(mass, grown, p.discs);
        kinetic += (mass - p.mass(i)) * norm2(p.velocity[i]) +
                   (inertia - p.inertia(i)) * norm2(p.angular_velocity[i]);
        strain += growth_force[i] * dr;
        p.radius[i] = grown;  // the mass and inertia follow (ParticleStore::mass, inertia)
        largest = std::max(largest, dr);
    }
    ledger.W_growth += 0.5 * kinetic + 0.5 * strain;
    since_build_ += largest;  // shrinking only widens the gaps
    growing_ = room;
    grew_ = changed;
}

void RadiusGrowth::increments(const ParticleStore& p, double time_step, std::vector<double>& last,
                              std::vector<double>& next) const {
    last.clear();
    next.clear();
    if (!grew_ && !growing_) return;
    last.assign(p.size(), 0.0);
    next.assign(p.size(), 0.0);
    const double factor = 1.0 + rate_ * time_step;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const ParticleId id = p.id[i];
        if (grew_) last[i] = increment_by_id_[id];
        if (growing_) next[i] = grown_radius(id, p.radius[i], factor) - p.radius[i];
    }
}

void RadiusGrowth::book_strain_work(const ParticleStore& p, std::span<const double> growth_force,
                                    energy::EnergyLedger& ledger) const {
    if (!grew_) return;
    double strain = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        strain += growth_force[i] * increment_by_id_[p.id[i]];
    ledger.W_growth += 0.5 * strain;
}

}  // namespace grainlab::engine
