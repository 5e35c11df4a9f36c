#include "grainlab/neighbor/neighbor_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

#include <fmt/format.h>

#include "grainlab/core/errors.hpp"

namespace grainlab::neighbor {
namespace {

using Key = std::uint64_t;

Key pair_key(ParticleId a, ParticleId b) {
    const auto lo = std::min(a, b), hi = std::max(a, b);
    return (static_cast<Key>(lo) << 32) | hi;
}

// History of the previous lists, keyed by particle ids so that it survives re-sorting.
struct SavedHistory {
    std::vector<std::pair<Key, std::size_t>> index;  // sorted by key
    std::vector<contact::ContactHistory> history;
    std::vector<bool> first_is_lower;  // tangential force is stored as the force on `first`

    const std::pair<Key, std::size_t>* find(Key k) const {
        auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(k, std::size_t{0}));
        return (it != index.end() && it->first == k) ? &*it : nullptr;
    }
    void sort() { std::sort(index.begin(), index.end()); }
};

bool has_history(const contact::ContactHistory& h) {
    return h.tangential_force != Vec3{} || h.tangential_strain_energy != 0.0 ||
           h.friction_dissipated != 0.0;
}

}  // namespace

bool NeighborSearch::needs_rebuild(const ParticleStore& particles,
                                   const std::optional<boundary::PeriodicBox>& box,
                                   double wall_move, double radius_growth) const {
    if (reference_positions_.size() != particles.size()) return true;
    Vec3 stretch{1.0, 1.0, 1.0};
    double stretch_change = 0.0;
    if (box)
        for (int a = 0; a < 3; ++a) {
            stretch[a] = box->length[a] / reference_lengths_[a];
            stretch_change = std::max(stretch_change, std::abs(stretch[a] - 1.0));
        }
    double particle_move2 = 0.0;
    if (stretch_change == 0.0) {
        for (std::size_t i = 0; i < particles.size(); ++i)
            particle_move2 =
                std::max(particle_move2, norm2(particles.position[i] - reference_positions_[i]));
    } else {
        const Vec3 o = box->origin;
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const Vec3 r = reference_positions_[i] - o;
            const Vec3 mapped = o + Vec3{r.x * stretch.x, r.y * stretch.y, r.z * stretch.z};
            particle_move2 = std::max(particle_move2, norm2(particles.position[i] - mapped));
        }
    }
    const double particle_move = std::sqrt(particle_move2) + radius_growth;
    if (2.0 * particle_move + (cutoff_ + 2.0 * radius_growth) * stretch_change > skin_)
        return true;
    return particle_move + wall_move > skin_;
}

void NeighborSearch::sort_by_cell(ParticleStore& particles,
                                  const std::optional<boundary::PeriodicBox>& box) {
    const std::size_t n = particles.size();
    if (box)
        for (Vec3& x : particles.position) x = box->wrap(x);
    const double r_max =
        n ? *std::max_element(particles.radius.begin(), particles.radius.end()) : 0.0;
    const double cutoff = std::max(2.0 * r_max + skin_, 1e-300);
    cutoff_ = cutoff;
    if (box)
        for (int a = 0; a < 3; ++a)
            if (box->periodic[a] && !(box->length[a] > 2.0 * cutoff))
                throw NumericalError(fmt::format(
                    "the periodic cell shrank to {:.6g} m along {}, below twice the largest "
                    "diameter plus the skin ({:.6g} m)",
                    box->length[a], "xyz"[a], 2.0 * cutoff));

    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    if (n) lo = hi = particles.position[0];
    for (const Vec3& x : particles.position)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], x[a]);
            hi[a] = std::max(hi[a], x[a]);
        }
    double extent[3];
    for (int a = 0; a < 3; ++a) {
        const bool periodic = box && box->periodic[a];
        lower_[a] = periodic ? box->origin[a] : lo[a];
        extent[a] = periodic ? box->length[a] : hi[a] - lo[a];
        cells_[a] = std::max(1, static_cast<int>(std::floor(extent[a] / cutoff)));
    }
    // A sparse gas in a large box must not allocate a huge grid: coarsen the longest axis.
    const std::size_t cell_limit = 4 * n + 64;
    auto total = [&] { return std::size_t(cells_[0]) * cells_[1] * cells_[2]; };
    while (total() > cell_limit) {
        int a = int(std::max_element(cells_, cells_ + 3) - cells_);
        cells_[a] = std::max(1, cells_[a] / 2);
    }
    for (int a = 0; a < 3; ++a) {
        // A periodic axis with fewer than three cells is searched as one cell by nearest image.
        if (box && box->periodic[a] && cells_[a] < 3) cells_[a] = 1;
        cell_size_[a] = extent[a] > 0.0 ? extent[a] / cells_[a] : cutoff;
    }

    std::vector<std::uint32_t> cell_of(n);
    for (std::size_t i = 0; i < n; ++i) {
        int c[3];
        for (int a = 0; a < 3; ++a) {
            c[a] = static_cast<int>(std::floor((particles.position[i][a] - lower_[a]) / cell_size_[a]));
            c[a] = std::clamp(c[a], 0, cells_[a] - 1);
        }
        cell_of[i] = static_cast<std::uint32_t>((c[2] * cells_[1] + c[1]) * cells_[0] + c[0]);
    }
    // Counting sort by cell: stable, so equal cells keep their previous relative order.
    cell_start_.assign(total() + 1, 0);
    for (std::uint32_t c : cell_of) ++cell_start_[c + 1];
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    std::vector<std::size_t> order(n);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = i;
    particles.permute(order);
}

void NeighborSearch::build_pairs(const ParticleStore& particles,
                                 const std::optional<boundary::PeriodicBox>& box,
                                 PairContacts& pairs) const {
    pairs.clear();
    int reach[3];
    for (int a = 0; a < 3; ++a) reach[a] = cells_[a] == 1 ? 0 : 1;
    for (int cz = 0; cz < cells_[2]; ++cz)
        for (int cy = 0; cy < cells_[1]; ++cy)
            for (int cx = 0; cx < cells_[0]; ++cx) {
                const int home = (cz * cells_[1] + cy) * cells_[0] + cx;
                for (std::uint32_t i = cell_start_[home]; i < cell_start_[home + 1]; ++i) {
                    const Vec3 xi = particles.position[i];
                    const double ri = particles.radius[i];
                    for (int oz = -reach[2]; oz <= reach[2]; ++oz)
                        for (int oy = -reach[1]; oy <= reach[1]; ++oy)
                            for (int ox = -reach[0]; ox <= reach[0]; ++ox) {
                                int c[3] = {cx + ox, cy + oy, cz + oz};
                                bool inside = true;
                                for (int a = 0; a < 3; ++a) {
                                    if (c[a] >= 0 && c[a] < cells_[a]) continue;
                                    if (box && box->periodic[a])
                                        c[a] = (c[a] + cells_[a]) % cells_[a];
                                    else
                                        inside = false;
                                }
                                if (!inside) continue;
                                const int other = (c[2] * cells_[1] + c[1]) * cells_[0] + c[0];
                                for (std::uint32_t j = std::max(cell_start_[other], i + 1);
                                     j < cell_start_[other + 1]; ++j) {
                                    Vec3 d;
                                    boundary::ImageCode code = boundary::no_image;
                                    if (box)
                                        code = box->nearest_image(xi, particles.position[j], d);
                                    else
                                        d = particles.position[j] - xi;
                                    const double reach_ij = ri + particles.radius[j] + skin_;
                                    if (norm2(d) < reach_ij * reach_ij) pairs.add(i, j, code);
                                }
                            }
                }
            }
}

void NeighborSearch::rebuild(ParticleStore& particles,
                             const std::optional<boundary::PeriodicBox>& box,
                             PairContacts& pairs) {
    // Save the history that exists, keyed by ids.
    SavedHistory saved_pairs;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        if (!has_history(pairs.history[k])) continue;
        const ParticleId a = particles.id[pairs.first[k]], b = particles.id[pairs.second[k]];
        saved_pairs.index.emplace_back(pair_key(a, b), saved_pairs.history.size());
        saved_pairs.history.push_back(pairs.history[k]);
        saved_pairs.first_is_lower.push_back(a < b);
    }
    saved_pairs.sort();

    sort_by_cell(particles, box);
    build_pairs(particles, box, pairs);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const ParticleId a = particles.id[pairs.first[k]], b = particles.id[pairs.second[k]];
        if (const auto* hit = saved_pairs.find(pair_key(a, b))) {
            contact::ContactHistory h = saved_pairs.history[hit->second];
            if (saved_pairs.first_is_lower[hit->second] != (a < b)) h.tangential_force = -h.tangential_force;
            pairs.history[k] = h;
        }
    }

    reference_positions_ = particles.position;
    if (box) reference_lengths_ = box->length;
    ++builds_;
}

std::size_t NeighborSearch::bytes() const {
    return reference_positions_.capacity() * sizeof(Vec3) +
           cell_start_.capacity() * sizeof(std::uint32_t);
}

}  // namespace grainlab::neighbor
