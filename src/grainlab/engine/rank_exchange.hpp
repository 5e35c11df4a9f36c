#pragma once
// What the ranks of a run exchange around the pair loop they split (chunk_share.hpp). Every
// rank holds the whole state; after a sweep each rank's own particles (the bodies of its own
// chunks) have their sums complete, and its own chunks their tallies, onsets, wall sums and
// contact histories, those of its particles' wall contacts included (wall_set.hpp). Each rank
// kicks its own particles (kick_pieces.hpp) and shares their motion after the drift, so that
// every rank has every position and velocity the rest of the step reads: the neighbours'
// sweeps the boundary chunks', a growth or onset forces every particle's. What every rank
// reads of the sweep (tallies, wall sums, onsets, growth forces, contact numbers) is shared
// at once, in place; the rest only when something reads it outside the step: the forces,
// the kicked velocities and the damping forces (an observation, a saved state, a stage's
// change) and the histories (also a list build), since within the step a rank reads those
// of its own particles and chunks alone.
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "grainlab/core/particles.hpp"
#include "grainlab/engine/chunk_share.hpp"
#include "grainlab/engine/chunk_sweep.hpp"
#include "grainlab/engine/dissipative_forces.hpp"
#include "grainlab/engine/kick_pieces.hpp"
#include "grainlab/engine/wall_set.hpp"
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
    // The sums in `sums`, each chunk's tally and onsets, and with onsets (which read them)
    // the forces and torques: every rank's own.
    void share_sweep(const parallel::RankTeam& team, const ChunkShare& share,
                     const neighbor::PairContacts& pairs, ParticleStore& p, const SweptSums& sums,
                     ChunkSweep& sweep);
    // Positions, velocities, spins (and ellipses' orientations) of every rank's particles.
    void share_motion(const parallel::RankTeam& team, const KickPieces& pieces, ParticleStore& p);
    // The same of the chunks beside this rank's own only (the last of the previous rank that
    // owns chunks, the first of the next), all its sweep reads of the others' particles: sent
    // between neighbours, point to point.
    void share_boundary_motion(const parallel::RankTeam& team, const ChunkShare& share,
                               const neighbor::PairContacts& pairs, ParticleStore& p);
    // Velocities, spins, forces, torques and the damping forces of every rank's particles,
    // and their positions (and orientations) too `with_positions`.
    void share_dynamics(const parallel::RankTeam& team, const KickPieces& pieces, ParticleStore& p,
                        DissipativeForces& dissipative, bool with_positions);
    // A wall set's chunk sums (wall_set.hpp), `walls` a chunk.
    struct ChunkSumsOf {
        std::vector<WallSums>* sums;
        std::size_t walls;
    };
    // Of the walls' sweep of each rank's own chunks: the chunks' tallies, their rows of each
    // wall set's chunk sums, and (where given: walls of features) the union of the features
    // the contacts touched (ascending and unique on every rank after).
    void share_wall_sweep(const parallel::RankTeam& team, const ChunkShare& share,
                          std::vector<ContactTally>& tallies,
                          std::initializer_list<ChunkSumsOf> chunk_sums,
                          std::vector<std::uint64_t>* touched);
    // Every rank's pairs found by a list build's search (neighbor_search.hpp, search_part),
    // concatenated in rank order into `found`.
    void join_found_pairs(const parallel::RankTeam& team, std::vector<std::uint32_t>& found);
    // The histories (slots, pools, friction totals) of every chunk: every rank's own.
    void share_histories(const parallel::RankTeam& team, const ChunkShare& share,
                         neighbor::PairContacts& pairs);
    // The histories of the wall contacts of every rank's own particles.
    void share_wall_histories(const parallel::RankTeam& team, const ChunkShare& share,
                              const neighbor::PairContacts& pairs, neighbor::WallContacts& contacts);

  private:
    // Scratch: each rank's byte range of an array, the bytes sent and received (to and from
    // every rank, the previous and the next), where each rank's begin, and each rank's first
    // particle.
    std::vector<std::size_t> ranges_;
    std::vector<std::byte> mine_, all_, to_previous_, from_previous_, to_next_, from_next_;
    std::vector<std::size_t> offsets_;
    std::vector<std::size_t> particle_first_;
};

}  // namespace grainlab::engine
