#pragma once
// Particle-wall candidate lists for any wall shape (a wall provides gap(x, r), or, made of
// features, features_near(x, reach, out)), and the carry-over of their contact history across
// a neighbour-list build, keyed by (particle id, wall index, feature) so that it survives the
// spatial re-sort of the particles.
#include <algorithm>
#include <compare>
#include <cstdint>
#include <vector>

#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::neighbor {

class SavedWallHistory {
  public:
    void save(const ParticleStore& particles, const WallContacts& contacts) {
        entries_.clear();
        for (std::size_t k = 0; k < contacts.size(); ++k) {
            const auto& h = contacts.history[k];
            if (h.tangential_force == Vec3{} && h.tangential_strain_energy == 0.0) continue;
            entries_.push_back(
                {key(particles.id[contacts.particle[k]], contacts.wall[k], contacts.feature[k]),
                 h});
        }
        std::sort(entries_.begin(), entries_.end(),
                  [](const Entry& a, const Entry& b) { return a.key < b.key; });
    }
    const contact::ContactHistory* find(ParticleId id, std::uint16_t wall,
                                        std::uint32_t feature = 0) const {
        const Key k = key(id, wall, feature);
        auto it = std::lower_bound(entries_.begin(), entries_.end(), k,
                                   [](const Entry& e, const Key& v) { return e.key < v; });
        return (it != entries_.end() && it->key == k) ? &it->history : nullptr;
    }

  private:
    struct Key {
        std::uint64_t particle_wall;
        std::uint32_t feature;
        auto operator<=>(const Key&) const = default;
    };
    struct Entry {
        Key key;
        contact::ContactHistory history;
    };
    static Key key(ParticleId id, std::uint16_t wall, std::uint32_t feature) {
        return {(static_cast<std::uint64_t>(id) << 16) | wall, feature};
    }
    std::vector<Entry> entries_;
};

// Lists every (particle, wall) pair whose gap is below the skin, with its saved history; for
// a wall of features, every (particle, wall, feature) within the skin of the sphere's
// surface, the features of one (particle, wall) contiguous and ascending (the force loop
// resolves them together).
template <class Wall>
void build_wall_candidates(const ParticleStore& particles, const std::vector<Wall>& walls,
                           double skin, const SavedWallHistory& saved, WallContacts& contacts) {
    contacts.clear();
    std::vector<std::uint32_t> near;
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const auto wall = static_cast<std::uint16_t>(w);
        for (std::uint32_t i = 0; i < particles.size(); ++i) {
            if constexpr (boundary::MultiContactWall<Wall>) {
                walls[w].features_near(particles.position[i], particles.radius[i] + skin, near);
                for (const std::uint32_t f : near) {
                    contacts.add(i, wall, f);
                    if (const auto* h = saved.find(particles.id[i], wall, f))
                        contacts.history.back() = *h;
                }
            } else if (walls[w].gap(particles.position[i], particles.radius[i]) < skin) {
                contacts.add(i, wall);
                if (const auto* h = saved.find(particles.id[i], wall)) contacts.history.back() = *h;
            }
        }
    }
}

}  // namespace grainlab::neighbor
