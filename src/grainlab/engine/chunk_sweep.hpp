#pragma once
// The order in which the pair loop sweeps the chunks of neighbor/pair_chunks.hpp, and the
// scratch it needs to sweep them on several threads.
//
// Two chunks conflict when both write a particle: a chunk writes the particles of its own
// and its two neighbouring chunks, so chunks up to two apart (cyclically) conflict. The
// colours give every conflicting pair an order, the lower colour first, and that order
// alone fixes the order in which each particle receives its contributions (and each chunk
// keeps its ledger terms apart, summed in chunk order). Any sweep that runs conflicting
// chunks in colour order therefore gives the same bits.
//
// Running the colours as phases (every chunk of colour 0, then of colour 1, ...) is one
// such sweep, but it touches a chunk's particles as neighbours of the chunk before it and
// then again one whole phase later, when their own layer's turn comes; from a few hundred
// thousand particles on they are no longer in the cache by then. This sweep takes, of the
// chunks whose conflicting predecessors are done, the one of lowest index: 0, 1, 4, 2, 5,
// 3, 8, 6, ... for four colours: nearly storage order, every chunk within three places of
// its index. With several threads each thread takes a run of whole colour groups (colours
// consecutive chunks starting at colour 0) and sweeps its chunks in that order, waiting
// only for predecessors that another thread owns, at the ends of its run. Every wait is for a chunk
// earlier in one global order that every thread follows, so the earliest unfinished chunk
// can always run: no thread waits forever.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "grainlab/engine/chunk_share.hpp"
#include "grainlab/engine/contact_onset.hpp"
#include "grainlab/engine/contact_tally.hpp"

namespace grainlab::engine {

class ChunkSweep {
  public:
    // Scratch, not state: a copy starts empty and is prepared by its first sweep.
    ChunkSweep() = default;
    ChunkSweep(const ChunkSweep&) {}
    ChunkSweep& operator=(const ChunkSweep& other) {
        if (this != &other) *this = ChunkSweep{};
        return *this;
    }
    ChunkSweep(ChunkSweep&&) noexcept = default;
    ChunkSweep& operator=(ChunkSweep&&) noexcept = default;

    // Makes the order of `count` chunks of `colours` colours (chunk c has colour
    // c mod colours; `count` is 1 or a multiple of `colours`, as the list build makes them).
    // Allocates only when the chunking changed.
    void prepare(std::size_t count, std::size_t colours);

    std::size_t count() const { return order_.size(); }
    // The chunks in the order every thread follows.
    const std::vector<std::uint32_t>& order() const { return order_; }
    // Chunks that must be done before chunk c starts (at most four).
    const std::uint32_t* predecessors_begin(std::size_t c) const {
        return predecessors_.data() + first_predecessor_[c];
    }
    const std::uint32_t* predecessors_end(std::size_t c) const {
        return predecessors_.data() + first_predecessor_[c + 1];
    }
    // The run of chunks that thread `thread` of `threads` owns, as offsets [first, last) from
    // the share's base (chunk_share.hpp): whole colour groups of a whole share, equal parts
    // of the chunks a rank sweeps otherwise.
    void owned_run(int thread, int threads, const ChunkShare& share, std::size_t& first,
                   std::size_t& last) const;
    // Adds the chunks' tallies to `tally` in chunk order.
    void add_tallies(ContactTally& tally) const {
        for (const ContactTally& t : tallies) tally.add(t);
    }

    // A new sweep: no chunk is done.
    void start_sweep();
    void mark_done(std::size_t c) { done_[c].store(sweep_, std::memory_order_release); }
    // Waits (spinning, then yielding) until chunk c is done in this sweep.
    void wait_for(std::size_t c) const;

    std::vector<ContactTally> tallies;  // one per chunk, summed in chunk order
    // Per chunk, in list order: the contacts whose onset force the step sets
    // (contact_onset.hpp), after the sweep, chunk by chunk.
    std::vector<std::vector<ContactOnset>> onsets;

    std::size_t bytes() const;

  private:
    std::size_t colours_ = 1;
    std::vector<std::uint32_t> order_;
    std::vector<std::uint32_t> first_predecessor_;
    std::vector<std::uint32_t> predecessors_;
    std::unique_ptr<std::atomic<std::uint32_t>[]> done_;  // the sweep that finished chunk c
    std::size_t done_capacity_ = 0;
    std::uint32_t sweep_ = 0;
};

}  // namespace grainlab::engine
