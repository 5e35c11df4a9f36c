#pragma once
// Removing particles from a running simulation (paper 003's "sugar substitution", and a way
// to loosen a packing): which particles go, the energy that leaves with them, and the contact
// lists compacted to the particles that stay, so that the next list build carries the history
// of the remaining contacts over as usual.
//
// The energy that leaves (booked in EnergyLedger::E_removed, docs/theory/sample-preparation.md,
// "Particle removal") is the kinetic energy of the removed particles and the strain energy of
// every contact they take part in: E_sn in closed form from the present geometry, as the force
// sweep computes it, and E_st from the contact's history.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "grainlab/core/particles.hpp"
#include "grainlab/engine/pair_kinematics.hpp"
#include "grainlab/engine/wall_set.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::engine {

struct RemovalPlan {
    static constexpr std::uint32_t gone = ~std::uint32_t{0};
    std::vector<char> removed;             // by storage index
    std::vector<std::size_t> kept;         // storage indices that stay, in storage order
    std::vector<std::uint32_t> new_index;  // by old storage index; `gone` for removed ones
};

// Throws InputError for an id that is not a particle's or is given twice.
RemovalPlan plan_removal(const ParticleStore& particles, std::span<const ParticleId> ids);

double removed_kinetic_energy(const ParticleStore& particles, const RemovalPlan& plan);

// Drops the contacts of removed particles and renumbers the others.
void compact_contacts(neighbor::PairContacts& pairs, const RemovalPlan& plan);
void compact_contacts(neighbor::WallContacts& contacts, const RemovalPlan& plan);

// E_sn of a contact from its geometry (velocity-free: the law runs on a copy of the history).
// At rest (kinematics without velocities): the law's E_sn of `kinematics`.
template <class Law, class Params>
double normal_strain_energy(const Params& params, contact::ContactKinematics kinematics,
                            const contact::ContactHistory& history) {
    contact::ContactHistory copy = history;
    kinematics.relative_velocity = {};
    kinematics.start_frame_velocity_change = {};
    kinematics.time_step = 0.0;
    return Law::evaluate(params, kinematics, copy).normal_strain_energy;
}

// Strain energy of the touching pairs that involve a removed particle.
template <class Table>
double removed_pair_strain_energy(const Table& table, const ParticleStore& p,
                                  const neighbor::PairContacts& pairs,
                                  const std::array<Vec3, 27>& shifts, const RemovalPlan& plan) {
    using Law = typename Table::Law_t;
    double energy = 0.0;
    pairs.for_each_pair([&](std::uint32_t i, std::size_t k,
                            const contact::ContactHistory& history) {
        const std::uint32_t j = pairs.second(k);
        if (!plan.removed[i] && !plan.removed[j]) return;
        const auto g = touching_pair(p, i, j, shifts[pairs.image(k)]);
        if (!g) return;
        energy += normal_strain_energy<Law>(table(p.material[i], p.material[j]),
                                            pair_kinematics(p, i, j, *g, nullptr, 0.0), history) +
                  history.tangential_strain_energy;
    });
    return energy;
}

// Strain energy of the wall contacts for which leaves(particle, wall) holds: those of removed
// particles, or of a removed wall (Simulation::remove_mesh_wall).
template <class Table, class Wall, class Leaves>
double leaving_wall_strain_energy(const Table& table, const ParticleStore& p,
                                  const WallSet<Wall>& set, Leaves&& leaves) {
    using Law = typename Table::Law_t;
    const auto& c = set.contacts;
    double energy = 0.0;
    auto add = [&](std::uint32_t i, std::uint16_t w, const boundary::WallContactPoint& point,
                   const contact::ContactHistory& history) {
        const double ri = p.radius[i];
        const contact::ContactKinematics at_rest{
            point.normal, point.overlap, ri, p.mass(i), {}, 0.0, {}, ri, ri};
        energy += normal_strain_energy<Law>(table(p.material[i], set.walls[w].material), at_rest,
                                            history);
    };
    if constexpr (boundary::MultiContactWall<Wall>) {
        std::vector<boundary::FeatureContact> resolved;
        for (std::size_t begin = 0; begin < c.size();) {
            std::size_t end = begin + 1;
            while (end < c.size() && c.particle[end] == c.particle[begin] &&
                   c.wall[end] == c.wall[begin])
                ++end;
            const std::uint32_t i = c.particle[begin];
            if (leaves(i, c.wall[begin])) {
                const std::span<const std::uint32_t> features(c.feature.data() + begin,
                                                              end - begin);
                particle_feature_contacts(set.walls[c.wall[begin]], p, i, features, resolved);
                for (const auto& f : resolved) add(i, c.wall[begin], f.point, {});
                for (std::size_t k = begin; k < end; ++k)
                    energy += c.history[k].tangential_strain_energy;
            }
            begin = end;
        }
    } else {
        for (std::size_t k = 0; k < c.size(); ++k) {
            const std::uint32_t i = c.particle[k];
            if (!leaves(i, c.wall[k])) continue;
            if (const auto point = particle_wall_contact(set.walls[c.wall[k]], p, i)) {
                add(i, c.wall[k], *point, c.history[k]);
                energy += c.history[k].tangential_strain_energy;
            }
        }
    }
    return energy;
}

template <class Table, class Wall>
double removed_wall_strain_energy(const Table& table, const ParticleStore& p,
                                  const WallSet<Wall>& set, const RemovalPlan& plan) {
    return leaving_wall_strain_energy(table, p, set,
                                      [&](std::uint32_t i, std::uint16_t) { return plan.removed[i]; });
}

}  // namespace grainlab::engine
