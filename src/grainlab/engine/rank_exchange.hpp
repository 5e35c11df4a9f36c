#pragma once
// What the ranks of a run exchange around the pair loop they split (chunk_share.hpp). Every
// rank holds the whole state; after a sweep each rank's own particles (the bodies of its own
// chunks) have their sums complete, and its own chunks their tallies, onsets and contact
// histories. The sweep's results are shared at once, in place, so every rank goes on with
// the values one process would have; the histories only when something reads them outside
// the sweep (a list build, an observation, a saved state), since the sweep itself reads a
// chunk's histories only on the ranks that sweep it.
#include <cstdint>
#include <vector>

#include "grainlab/core/particles.hpp"
#include "grainlab/engine/chunk_share.hpp"
#include "grainlab/engine/chunk_sweep.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/neighbor/contact_lists.hpp"
#include "grainlab/parallel/rank_team.hpp"

namespace grainlab::engine {

// The per-particle sums the sweep wrote (nullptr: not this step's).
struct SweptSums {
    DashpotSums* dashpots = nullptr;
    std::vector<double>* growth_force = nullptr;
    std::vector<std::uint8_t>* contact_count = nullptr;
    bool onsets = false;
};

class RankExchange {
  public:
    // Forces, torques, the sums in `sums`, each chunk's tally and onsets: every rank's own.
    void share_sweep(const parallel::RankTeam& team, const ChunkShare& share,
                     const neighbor::PairContacts& pairs, ParticleStore& p, const SweptSums& sums,
                     ChunkSweep& sweep);
    // The histories (slots, pools, friction totals) of every chunk: every rank's own.
    void share_histories(const parallel::RankTeam& team, const ChunkShare& share,
                         neighbor::PairContacts& pairs);

  private:
    // Scratch: each rank's byte range of an array, the bytes sent and received.
    std::vector<std::size_t> ranges_;
    std::vector<std::byte> mine_, all_;
    std::vector<std::size_t> offsets_;
};

}  // namespace grainlab::engine
