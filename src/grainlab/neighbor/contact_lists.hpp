#pragma once
// Verlet lists with the contact history of each candidate pair, in structure-of-arrays form.
// A pair is listed when its gap is below the skin; it holds a history slot (history_pool.hpp)
// from the step its bodies touch to the step they separate.
//
// The pairs are stored in rows by their first body and cut into chunks of whole layers of
// the cell grid (pair_chunks.hpp) so that the force loop can run chunks in parallel without
// two threads ever writing the same particle.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/contact/contact_state.hpp"
#include "grainlab/neighbor/history_pool.hpp"
#include "grainlab/neighbor/packed_partner.hpp"
#include "grainlab/neighbor/pair_chunks.hpp"

namespace grainlab::neighbor {

struct PairContacts {
    static constexpr std::uint32_t no_slot = HistoryPool::no_slot;

    // Compressed rows: the pairs whose first body (the lower storage index) is i are
    // [row_start[i], row_start[i + 1]); one row per particle, empty before the first build.
    std::vector<std::uint32_t> row_start;
    std::vector<std::uint32_t> partner;  // body j and its periodic image (packed_partner.hpp)
    // The pair's slot in its chunk's history pool while its bodies touch, else no_slot.
    std::vector<std::uint32_t> history_slot;
    std::vector<HistoryPool> history_pools;  // one per chunk
    // Frictional dissipation of each pair since its bodies last touched (paper 002, eq 30),
    // kept only while a stage asks for it (rose diagrams of dissipation), otherwise empty:
    // the ledger itself needs only each step's sum.
    std::vector<double> friction_total;
    bool tracking_friction = false;  // friction_total is sized with the list while set
    PairChunks chunks;

    std::size_t size() const { return partner.size(); }
    std::size_t rows() const { return row_start.empty() ? 0 : row_start.size() - 1; }
    std::uint32_t second(std::size_t k) const { return partner_index(partner[k]); }
    boundary::ImageCode image(std::size_t k) const { return partner_image(partner[k]); }
    // The first body of pair k, by bisection of the rows: for checks and single look-ups;
    // loops walk the rows instead.
    std::uint32_t first(std::size_t k) const {
        const auto after = std::upper_bound(row_start.begin(), row_start.end(), k);
        return static_cast<std::uint32_t>(after - row_start.begin() - 1);
    }
    // Pairs of chunk c: the rows of its bodies.
    std::size_t chunk_begin(std::size_t c) const { return row_start[chunks.first_body[c]]; }
    std::size_t chunk_end(std::size_t c) const { return row_start[chunks.first_body[c + 1]]; }
    // The chunk that holds pair k.
    std::size_t chunk_of(std::size_t k) const {
        const std::uint32_t i = first(k);
        const auto after = std::upper_bound(chunks.first_body.begin(), chunks.first_body.end(), i);
        return static_cast<std::size_t>(after - chunks.first_body.begin() - 1);
    }

    // Visits every pair in list order as visit(i, k, history), i the first body, with the
    // pair's history (zero without a slot): the loop of readers outside the force sweep,
    // which, like the sweep, walks chunk by chunk with the chunk's pool at hand.
    template <class Visit>
    void for_each_pair(Visit&& visit) const {
        static const contact::ContactHistory none{};
        for (std::size_t c = 0; c < chunks.count(); ++c) {
            const HistoryPool& pool = history_pools[c];
            for (std::uint32_t i = chunks.first_body[c]; i < chunks.first_body[c + 1]; ++i)
                for (std::size_t k = row_start[i]; k < row_start[i + 1]; ++k)
                    visit(i, k, history_slot[k] == no_slot ? none : pool[history_slot[k]]);
        }
    }
    // The history of pair k (zero for a pair without a slot), by bisection: for checks and
    // single look-ups.
    contact::ContactHistory history_of(std::size_t k) const {
        if (history_slot[k] == no_slot) return {};
        return history_pools[chunk_of(k)][history_slot[k]];
    }
    // Gives pair k a slot, if it has none, and sets its history.
    void set_history(std::size_t k, const contact::ContactHistory& h) {
        HistoryPool& pool = history_pools[chunk_of(k)];
        if (history_slot[k] == no_slot) history_slot[k] = pool.take();
        pool[history_slot[k]] = h;
    }

    void clear() {
        row_start.clear();
        partner.clear();
        history_slot.clear();
        history_pools.clear();
        friction_total.clear();
        chunks = {};
    }
    // Releases spare capacity after a build: the lists are sized exactly until the next one.
    void shrink_to_fit() {
        row_start.shrink_to_fit();
        partner.shrink_to_fit();
        history_slot.shrink_to_fit();
        friction_total.shrink_to_fit();
    }

    std::size_t bytes() const {
        std::size_t b = (row_start.capacity() + partner.capacity() + history_slot.capacity()) *
                            sizeof(std::uint32_t) +
                        history_pools.capacity() * sizeof(HistoryPool) +
                        friction_total.capacity() * sizeof(double) + chunks.bytes();
        for (const HistoryPool& pool : history_pools) b += pool.bytes();
        return b;
    }
};

// Particle-wall candidates. A wall made of features (a mesh) lists one candidate per
// (particle, wall, facet) within reach, the candidates of one (particle, wall) contiguous and
// ascending by feature; other shapes list feature 0.
struct WallContacts {
    std::vector<std::uint32_t> particle;  // storage index
    std::vector<std::uint16_t> wall;      // index into the simulation's walls of one shape
    std::vector<std::uint32_t> feature;   // facet of a mesh, 0 otherwise
    std::vector<contact::ContactHistory> history;

    std::size_t size() const { return particle.size(); }
    void clear() {
        particle.clear();
        wall.clear();
        feature.clear();
        history.clear();
    }
    void add(std::uint32_t i, std::uint16_t w, std::uint32_t f = 0) {
        particle.push_back(i);
        wall.push_back(w);
        feature.push_back(f);
        history.push_back({});
    }
    std::size_t bytes() const {
        return particle.capacity() * sizeof(std::uint32_t) +
               wall.capacity() * sizeof(std::uint16_t) +
               feature.capacity() * sizeof(std::uint32_t) +
               history.capacity() * sizeof(contact::ContactHistory);
    }
};

}  // namespace grainlab::neighbor
