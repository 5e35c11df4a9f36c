#pragma once
// Verlet lists with the contact history of each candidate pair, in structure-of-arrays form.
// A pair is listed when its gap is below the skin; it holds a history slot (history_pool.hpp)
// from the step its bodies touch to the step they separate.
//
// The pairs are stored in rows by their first body and cut into chunks of whole layers of
// the cell grid (pair_chunks.hpp) so that the force loop can run chunks in parallel without
// two threads ever writing the same particle; each chunk's pairs are cut into blocks of at
// most 65,535, each with its own history pool, so that a pair's slot takes 2 bytes.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/contact/contact_state.hpp"
#include "grainlab/neighbor/history_pool.hpp"
#include "grainlab/neighbor/packed_partner.hpp"
#include "grainlab/neighbor/pair_chunks.hpp"

namespace grainlab::neighbor {

// The pools of one chunk's blocks, handed out as the chunk's pairs are visited in list
// order: at(k) must be asked for every pair of the chunk, k ascending, and moves on to the
// next block's pool where a block ends (one predictable compare per pair, no division).
template <class Pool>  // HistoryPool, or const HistoryPool for readers
class BlockPools {
  public:
    BlockPools(Pool* first, std::size_t chunk_begin, std::size_t chunk_end,
               std::size_t block_pairs)
        : next_(first), block_end_(chunk_begin), chunk_end_(chunk_end), block_pairs_(block_pairs) {}

    Pool& at(std::size_t k) {
        if (k == block_end_) {
            pool_ = next_++;
            block_end_ = std::min(block_end_ + block_pairs_, chunk_end_);
        }
        return *pool_;
    }

  private:
    Pool* next_;
    Pool* pool_ = nullptr;
    std::size_t block_end_, chunk_end_, block_pairs_;
};

struct PairContacts {
    using Slot = HistoryPool::Slot;
    static constexpr Slot no_slot = HistoryPool::no_slot;

    // Compressed rows: the pairs whose first body (the lower storage index) is i are
    // [row_start[i], row_start[i + 1]); one row per particle, empty before the first build.
    std::vector<std::uint32_t> row_start;
    std::vector<std::uint32_t> partner;  // body j and its periodic image (packed_partner.hpp)
    // The pair's slot in its block's history pool while its bodies touch, else no_slot.
    std::vector<Slot> history_slot;
    std::vector<HistoryPool> history_pools;  // one per block (pair_chunks.hpp)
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

    // The block that holds pair k, by bisection.
    std::size_t block_of(std::size_t k) const {
        const std::size_t c = chunk_of(k);
        return chunks.first_block[c] + (k - chunk_begin(c)) / chunks.block_pairs;
    }
    // The pools of chunk c's blocks, for a walk of its pairs in list order.
    BlockPools<HistoryPool> block_pools(std::size_t c) {
        return {history_pools.data() + chunks.first_block[c], chunk_begin(c), chunk_end(c),
                chunks.block_pairs};
    }
    BlockPools<const HistoryPool> block_pools(std::size_t c) const {
        return {history_pools.data() + chunks.first_block[c], chunk_begin(c), chunk_end(c),
                chunks.block_pairs};
    }

    // Cuts the pairs of every chunk into blocks of `block_pairs` (1 to max_block_pairs), each
    // with an empty pool: after the chunks are cut, before any slot is taken.
    void cut_blocks(std::uint32_t block_pairs) {
        chunks.block_pairs = block_pairs;
        chunks.first_block.assign(chunks.count() + 1, 0);
        if (chunks.count() == 0) chunks.first_block.clear();
        for (std::size_t c = 0; c < chunks.count(); ++c)
            chunks.first_block[c + 1] =
                chunks.first_block[c] + static_cast<std::uint32_t>(
                                            (chunk_end(c) - chunk_begin(c) + block_pairs - 1) /
                                            block_pairs);
        history_pools.assign(chunks.blocks(), {});
    }

    // Visits every pair in list order as visit(i, k, pool), i the first body, with the pool of
    // the pair's block: for the builders that take slots.
    template <class Visit>
    void for_each_pair_pool(Visit&& visit) {
        walk(*this, visit);
    }
    template <class Visit>
    void for_each_pair_pool(Visit&& visit) const {
        walk(*this, visit);
    }
    // Visits every pair in list order as visit(i, k, history), i the first body, with the
    // pair's history (zero without a slot): the loop of readers outside the force sweep,
    // which, like the sweep, walks chunk by chunk with the block's pool at hand.
    template <class Visit>
    void for_each_pair(Visit&& visit) const {
        static const contact::ContactHistory none{};
        walk(*this, [&](std::uint32_t i, std::size_t k, const HistoryPool& pool) {
            visit(i, k, history_slot[k] == no_slot ? none : pool[history_slot[k]]);
        });
    }
    // The history of pair k (zero for a pair without a slot), by bisection: for checks and
    // single look-ups.
    contact::ContactHistory history_of(std::size_t k) const {
        if (history_slot[k] == no_slot) return {};
        return history_pools[block_of(k)][history_slot[k]];
    }
    // Gives pair k a slot, if it has none, and sets its history.
    void set_history(std::size_t k, const contact::ContactHistory& h) {
        HistoryPool& pool = history_pools[block_of(k)];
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
        std::size_t b = (row_start.capacity() + partner.capacity()) * sizeof(std::uint32_t) +
                        history_slot.capacity() * sizeof(Slot) +
                        history_pools.capacity() * sizeof(HistoryPool) +
                        friction_total.capacity() * sizeof(double) + chunks.bytes();
        for (const HistoryPool& pool : history_pools) b += pool.bytes();
        return b;
    }

  private:
    template <class Self, class Visit>
    static void walk(Self& self, Visit&& visit) {
        for (std::size_t c = 0; c < self.chunks.count(); ++c) {
            auto pools = self.block_pools(c);
            for (std::uint32_t i = self.chunks.first_body[c]; i < self.chunks.first_body[c + 1];
                 ++i)
                for (std::size_t k = self.row_start[i]; k < self.row_start[i + 1]; ++k)
                    visit(i, k, pools.at(k));
        }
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
