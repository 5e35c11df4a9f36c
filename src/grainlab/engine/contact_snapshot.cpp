#include "grainlab/engine/contact_snapshot.hpp"

#include <array>
#include <cmath>
#include <unordered_map>
#include <variant>

#include "grainlab/engine/pair_kinematics.hpp"

namespace grainlab::engine {

namespace {

std::uint64_t onset_key(std::uint32_t first, std::uint32_t second) {
    return (std::uint64_t{first} << 32) | second;
}

// The records' forces as the last step applied them: the law's, with the normal force of
// the contacts that started or ended set as contact_onset.hpp does. A contact is found by its
// bodies (particle, partner or wall number) and, for a wall, its normal: a mesh wall touches
// one particle at several features, each with its own normal, evaluated by the same code
// here and in the step.
void apply_onsets(std::vector<ContactRecord>& records, const std::vector<ContactOnset>& onsets) {
    std::unordered_multimap<std::uint64_t, const ContactOnset*> changed;
    for (const ContactOnset& c : onsets)
        if (c.change != 0.0)
            changed.emplace(onset_key(c.i, c.j == ContactOnset::wall
                                               ? static_cast<std::uint32_t>(c.wall_number)
                                               : c.j),
                            &c);
    if (changed.empty()) return;
    for (ContactRecord& r : records) {
        const auto [first, last] = changed.equal_range(onset_key(r.first, r.second));
        for (auto it = first; it != last; ++it) {
            if (r.wall >= 0 && it->second->normal != r.normal) continue;
            r.force_on_i -= r.normal * it->second->change;
            r.normal_force += it->second->change;
            break;
        }
    }
}

}  // namespace

std::vector<ContactRecord> contact_snapshot(const Simulation& sim) {
    const ParticleStore& p = sim.particles();
    const neighbor::PairContacts& pairs = sim.pair_contacts();
    const auto shifts = sim.box() ? sim.box()->shift_table() : std::array<Vec3, 27>{};
    const boundary::VelocityGradient contact_gradient = sim.contact_velocity_gradient();
    const boundary::VelocityGradient* velocity_gradient =
        sim.cell_loading().deforms() ? &contact_gradient : nullptr;
    std::vector<ContactRecord> out;
    std::visit(
        [&](const auto& table) {
            using Law = typename std::decay_t<decltype(table)>::Law_t;
            pairs.for_each_pair([&](std::uint32_t i, std::size_t k,
                                    const contact::ContactHistory& stored) {
                const std::uint32_t j = pairs.second(k);
                const auto g = touching_pair(p, i, j, shifts[pairs.image(k)]);
                if (!g) return;
                const auto& params = table(p.material[i], p.material[j]);
                contact::ContactHistory history = stored;  // a copy: state is kept
                const contact::ContactResponse r = Law::evaluate(
                    params, pair_kinematics(p, i, j, *g, velocity_gradient, 0.0), history);
                out.push_back(contact_record(i, j, -1, g->branch, g->normal, g->overlap, r,
                                             history, params.friction));
            });
        },
        sim.contact_model());
    for (const auto& onsets : sim.pair_onsets()) apply_onsets(out, onsets);
    return out;
}

std::vector<ContactRecord> wall_contact_snapshot(const Simulation& sim) {
    std::vector<ContactRecord> out;
    if (sim.walls().empty() && sim.cylinders().empty() && sim.meshes().empty()) return out;
    // Copies: the force loop sums into the particles and the walls and updates the history.
    ParticleStore p = sim.particles();
    auto planes = sim.plane_walls();
    auto cylinders = sim.cylinder_walls();
    auto meshes = sim.mesh_walls();
    ContactTally tally;
    // Every contact, as one chunk of every particle.
    const std::array<std::uint32_t, 2> all{0, static_cast<std::uint32_t>(p.size())};
    const WallChunks chunks{all, 0, 1, std::span<ContactTally>(&tally, 1)};
    const auto planes_count = static_cast<std::uint32_t>(planes.size());
    const auto cylinders_count = static_cast<std::uint32_t>(cylinders.size());
    std::visit(
        [&](const auto& table) {
            wall_forces(table, p, planes, 0.0, chunks, nullptr, false, 0, nullptr, &out);
            wall_forces(table, p, cylinders, 0.0, chunks, nullptr, false, planes_count, nullptr,
                        &out);
            wall_forces(table, p, meshes, 0.0, chunks, nullptr, false,
                        planes_count + cylinders_count, nullptr, &out);
        },
        sim.contact_model());
    apply_onsets(out, sim.wall_onsets());
    return out;
}

}  // namespace grainlab::engine
