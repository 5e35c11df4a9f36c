// What an observed step gathers (the Simulation's Observation: coordination, unbalanced
// force, stress, void ratio, strains), the stress response a growth servo reads, and the
// health check that turns a blow-up into a diagnosis.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "grainlab/core/errors.hpp"
#include "grainlab/engine/simulation.hpp"

namespace grainlab::engine {

std::optional<Simulation::GrowthResponse> Simulation::growth_response() const {
    const auto volume = geometry().volume();
    if (!tally_has_stress_ || !volume) return std::nullopt;
    const auto& s = tally_.stress_sum;
    // The mean of the normal stresses of the axes there are (analysis/stress_invariants.hpp):
    // in 2D the plane's two, szz being exactly 0 there.
    const double axes = particles_.discs ? 2.0 : 3.0;
    return GrowthResponse{(s[0] + s[4] + s[8]) / (axes * *volume),
                          tally_.growth_stiffness_sum / (axes * *volume)};
}

void Simulation::finish_observation() {
    share_dynamics();  // the velocities and unbalanced forces of every particle
    Observation o;
    const std::size_t n = particles_.size();
    o.contacts = tally_.contacts;
    o.coordination = n ? 2.0 * tally_.contacts / n : 0.0;
    // Thornton (2000): Zm = (2 C - N1) / (N - N0 - N1).
    std::size_t n0 = 0, n1 = 0;
    for (std::uint8_t c : contact_count_) {
        n0 += c == 0;
        n1 += c == 1;
    }
    const double mechanical_particles = double(n) - n0 - n1;
    o.mechanical_coordination =
        mechanical_particles > 0 ? (2.0 * tally_.contacts - n1) / mechanical_particles : 0.0;
    o.sliding_fraction = tally_.contacts ? double(tally_.sliding) / tally_.contacts : 0.0;
    o.mean_normal_force = tally_.contacts ? tally_.normal_force_sum / tally_.contacts : 0.0;
    double unbalanced = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i < contact_count_.size() && contact_count_[i] >= 2)
            o.kinetic_energy_mechanical +=
                0.5 * (particles_.mass(i) * norm2(particles_.velocity[i]) +
                       particles_.inertia(i) * norm2(particles_.angular_velocity[i]));
        Vec3 f = particles_.force[i];  // contacts, walls, gravity and body damping
        if (dissipative_.local.enabled()) f -= dissipative_.local.force[i];
        if (dissipative_.viscous.enabled()) f -= dissipative_.viscous.force[i];
        unbalanced += norm(f);
    }
    o.unbalanced_force_ratio = o.mean_normal_force > 0.0
                                   ? unbalanced / double(n) / o.mean_normal_force
                                   : std::numeric_limits<double>::infinity();
    o.strain = strain_;
    const SampleGeometry g = geometry();
    if (!cell_loading_.deforms())
        for (int a = 0; a < 3; ++a)  // natural strain from the boundaries' extent
            if (g.extent[a] && initial_geometry_.extent[a])
                o.strain.normal[a] = std::log(*initial_geometry_.extent[a] / *g.extent[a]);
    o.planar = particles_.discs;
    if (const auto volume = g.volume()) {
        o.has_stress = true;
        o.volume = *volume;
        for (int k = 0; k < 9; ++k) o.stress[k] = tally_.stress_sum[k] / *volume;
        o.void_ratio = *volume / particles_.solid_volume() - 1.0;
    }
    observation_ = o;
}

void Simulation::check_health() const {
    const double kinetic = ledger_.kinetic();
    if (!std::isfinite(kinetic) || !std::isfinite(ledger_.E_strain_n))
        throw NumericalError(fmt::format(
            "non-finite energy at step {} (t = {:.6g} s): kinetic {} J, normal strain {} J; "
            "the time step {:.4g} s is probably too large",
            step_count_, time_, kinetic, ledger_.E_strain_n, settings_.time_step));
    if (tally_.worst_overlap_ratio > settings_.failure_overlap_ratio) {
        const auto& p = particles_;
        const std::string partner = tally_.worst_is_wall
                                        ? fmt::format("wall '{}'", wall_name(tally_.worst_second))
                                        : fmt::format("particle {}", p.id[tally_.worst_second]);
        throw NumericalError(fmt::format(
            "overlap of {:.3g} x the radius between particle {} and {} at step {} "
            "(t = {:.6g} s), above the failure threshold {:.3g}; the time step {:.4g} s is too "
            "large or the loading too fast",
            tally_.worst_overlap_ratio, p.id[tally_.worst_first], partner, step_count_, time_,
            settings_.failure_overlap_ratio, settings_.time_step));
    }
}

}  // namespace grainlab::engine
