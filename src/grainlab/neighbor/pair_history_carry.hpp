#pragma once
// The contact histories of the pair list across a rebuild, which re-sorts the particles and
// lists the pairs anew: saved by the ids of each pair's bodies before, given back to the
// pairs that persist after.
//
// The saved histories are grouped by the lower id of their pair (a compressed row per id,
// ascending by the higher id), so finding a listed pair's history bisects the saved pairs of
// one id: a few for a narrow grading, where a bisection of every saved pair would cost some
// 16 scattered reads per listed pair. The new list's chunks (pair_chunks.hpp) take their histories apart,
// each chunk's pools in its own list order, so the chunks are carried in parallel with the
// same slots as one thread, and a rank of a run may carry only the chunks it sweeps
// (engine/chunk_share.hpp): the others' come from their owners.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/contact/contact_state.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/neighbor/contact_lists.hpp"

namespace grainlab::neighbor {

class PairHistoryCarry {
  public:
    // Keeps every history of `pairs` that holds something, by its bodies' ids.
    void save(const ParticleStore& particles, const PairContacts& pairs);

    // Into `pairs`, freshly listed and cut into blocks (no slot taken yet), for each chunk c
    // with carries(c): each block's pool gets room for its pairs that touch now or carry a
    // history (the contacts of the next force sweep), then the carried histories, in list
    // order. The other chunks keep empty pools. Frees what was saved.
    void carry(const ParticleStore& particles, const std::optional<boundary::PeriodicBox>& box,
               PairContacts& pairs, const std::function<bool(std::size_t)>& carries);

  private:
    static constexpr std::uint32_t not_saved = ~std::uint32_t{0};
    // The saved history of the pair of ids (a, b), or not_saved.
    std::uint32_t find(ParticleId a, ParticleId b) const;

    // The saved pairs of lower id l are [start_[l], start_[l + 1]), ascending by their
    // higher ids.
    std::vector<std::uint32_t> start_;
    std::vector<ParticleId> higher_;
    std::vector<contact::ContactHistory> history_;
    std::vector<double> friction_total_;  // while the pairs track it
    // The tangential force is stored as the force on the pair's first body: whether that was
    // the lower id.
    std::vector<std::uint8_t> first_is_lower_;
};

}  // namespace grainlab::neighbor
