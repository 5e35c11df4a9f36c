#pragma once
// Particle-wall candidate lists for any wall shape (a wall provides gap(x, r)), and the
// carry-over of their contact history across a neighbour-list build, keyed by
// (particle id, wall index) so that it survives the spatial re-sort of the particles.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "grainlab/core/particles.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::neighbor {

class SavedWallHistory {
public:
    void save(const ParticleStore& particles, const WallContacts& contacts) {
        entries_.clear();
        for (std::size_t k = 0; k < contacts.size(); ++k) {
            const auto& h = contacts.history[k];
            if (h.tangential_force == Vec3{} && h.tangential_strain_energy == 0.0 &&
                h.friction_dissipated == 0.0)
                continue;
            entries_.push_back({key(particles.id[contacts.particle[k]], contacts.wall[k]), h});
        }
        std::sort(entries_.begin(), entries_.end(),
                  [](const Entry& a, const Entry& b) { return a.key < b.key; });
    }
    const contact::ContactHistory* find(ParticleId id, std::uint16_t wall) const {
        const std::uint64_t k = key(id, wall);
        auto it = std::lower_bound(entries_.begin(), entries_.end(), k,
                                   [](const Entry& e, std::uint64_t v) { return e.key < v; });
        return (it != entries_.end() && it->key == k) ? &it->history : nullptr;
    }

private:
    struct Entry {
        std::uint64_t key;
        contact::ContactHistory history;
    };
    static std::uint64_t key(ParticleId id, std::uint16_t wall) {
        return (static_cast<std::uint64_t>(id) << 16) | wall;
    }
    std::vector<Entry> entries_;
};

// Lists every (particle, wall) pair whose gap is below the skin, with its saved history.
template <class Wall>
void build_wall_candidates(const ParticleStore& particles, const std::vector<Wall>& walls,
                           double skin, const SavedWallHistory& saved, WallContacts& contacts) {
    contacts.clear();
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (std::uint32_t i = 0; i < particles.size(); ++i)
            if (walls[w].gap(particles.position[i], particles.radius[i]) < skin) {
                contacts.add(i, static_cast<std::uint16_t>(w));
                if (const auto* h = saved.find(particles.id[i], static_cast<std::uint16_t>(w)))
                    contacts.history.back() = *h;
            }
}

}  // namespace grainlab::neighbor
