#pragma once
// The tangential history of the touching pairs of one block of the pair list
// (pair_chunks.hpp). A listed pair holds a slot index into its block's pool while its bodies
// touch and `no_slot` otherwise, so the 32 bytes of history are spent on contacts only
// (about two thirds of the listed pairs in a dense packing), not on every candidate.
//
// A slot index is 16 bits, two bytes per listed pair: a pool never holds more slots than its
// block lists pairs, and a block lists at most `max_slots` = 65,535 of them, so every index
// fits below `no_slot` = 0xFFFF.
//
// Each block belongs to one chunk, which exactly one thread sweeps in list order, so taking
// and freeing slots of a pool needs no locking and gives the same slots for any number of
// threads: a saved state does not depend on the thread count either. The neighbour build
// reserves room for the block's touching pairs plus a margin, so that the step loop
// essentially never allocates; beyond it the pool grows by the same margin.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "grainlab/contact/contact_state.hpp"

namespace grainlab::neighbor {

class HistoryPool {
  public:
    using Slot = std::uint16_t;
    static constexpr Slot no_slot = std::numeric_limits<Slot>::max();
    static constexpr std::size_t max_slots = no_slot;  // indices 0 .. no_slot - 1

    // Empties the pool, with room for `contacts` slots and the margin.
    void reset(std::size_t contacts) {
        std::vector<contact::ContactHistory> fresh;
        fresh.reserve(room_for(contacts));
        slots_ = std::move(fresh);
        free_head_ = no_slot;
    }

    // A zeroed slot: the one freed last, else a new one.
    Slot take() {
        if (free_head_ != no_slot) {
            const Slot slot = free_head_;
            free_head_ = next_free(slot);
            slots_[slot] = {};
            return slot;
        }
        if (slots_.size() == slots_.capacity()) slots_.reserve(room_for(slots_.size()));
        slots_.push_back({});
        return static_cast<Slot>(slots_.size() - 1);
    }

    // Returns a slot whose bodies no longer touch.
    void free(Slot slot) {
        // A free slot holds the index of the next free one in its energy field: the free list
        // costs no memory of its own (16-bit indices are exact in a double).
        slots_[slot] = {};
        slots_[slot].tangential_strain_energy = static_cast<double>(free_head_);
        free_head_ = slot;
    }

    contact::ContactHistory& operator[](Slot slot) { return slots_[slot]; }
    const contact::ContactHistory& operator[](Slot slot) const { return slots_[slot]; }

    std::size_t size() const { return slots_.size(); }  // taken and free slots
    std::size_t bytes() const { return slots_.capacity() * sizeof(contact::ContactHistory); }

    // The slots and the free list, exactly (engine/state_archive.hpp); a restored pool gets
    // its margin back so that the resumed steps do not allocate either.
    template <class Io>
    void transfer_state(Io& io) {
        io(slots_);
        io(free_head_);
        if constexpr (Io::reading) {
            if (slots_.size() > max_slots) io.fail("a history pool beyond 16-bit slots");
            if (!free_list_is_sound())
                io.fail("a history pool whose free list leaves the pool or loops");
            slots_.reserve(room_for(slots_.size()));
        }
    }

  private:
    // Contacts form and break between two builds; a dense packing at rest changes a few of
    // its contacts, a compression gains some. 1/32 more and 8 slots cover both in practice;
    // no pool needs more than max_slots.
    static std::size_t room_for(std::size_t contacts) {
        return std::min(contacts + contacts / 32 + 8, max_slots);
    }

    // Each free slot links to the next inside the pool (or to no_slot), as a whole number a
    // Slot holds, and the list ends within as many links as the pool has slots.
    bool free_list_is_sound() const {
        Slot slot = free_head_;
        for (std::size_t links = 0; slot != no_slot; ++links) {
            if (slot >= slots_.size() || links >= slots_.size()) return false;
            const double next = slots_[slot].tangential_strain_energy;
            if (!(next >= 0.0 && next <= no_slot) || next != static_cast<double>(static_cast<Slot>(next)))
                return false;
            slot = next_free(slot);
        }
        return true;
    }

    Slot next_free(Slot slot) const {
        return static_cast<Slot>(slots_[slot].tangential_strain_energy);
    }

    std::vector<contact::ContactHistory> slots_;
    Slot free_head_ = no_slot;
};

}  // namespace grainlab::neighbor
