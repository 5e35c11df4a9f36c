#pragma once
// Cell-grid neighbour search feeding Verlet lists with a skin. The lists are rebuilt when
// any particle has moved more than half the skin (or a wall and a particle together more
// than the skin) since the last build. At each build particles are sorted by cell for
// memory locality and the contact history is carried over by matching particle ids.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/neighbor/contact_lists.hpp"
#include "grainlab/neighbor/pair_history_carry.hpp"
#include "grainlab/neighbor/reference_positions.hpp"

namespace grainlab::neighbor {

class NeighborSearch {
  public:
    // `block_pairs`: the listed pairs per history block (pair_chunks.hpp), 1 to
    // PairChunks::max_block_pairs. Any value gives the same results; the largest, the fewest
    // pools. Tests lower it to run many blocks on a small sample.
    explicit NeighborSearch(double skin,
                            std::uint32_t block_pairs = PairChunks::max_block_pairs);

    double skin() const { return skin_; }
    std::size_t builds() const { return builds_; }

    // Rebuild criterion. In a deforming cell the displacement is measured from the
    // reference positions mapped by the cell's deformation since the build,
    // F = H H_ref^-1 (stretch and tilt change alike), and the affine change F - I of a pair
    // within reach counts too.
    // `wall_move` is the largest displacement of a wall surface since the last build;
    // `radius_growth` the largest increase of a radius since then, which closes a gap as a
    // displacement of the same length does.
    bool needs_rebuild(const ParticleStore& particles,
                       const std::optional<boundary::PeriodicBox>& box, double wall_move,
                       double radius_growth = 0.0) const;
    // The same in two parts, for particles spread over ranks: the largest squared
    // displacement of the particles [begin, end) (infinite when the list was built for
    // another count), and the decision from the largest of all of them.
    double largest_move2(const ParticleStore& particles,
                         const std::optional<boundary::PeriodicBox>& box, std::size_t begin,
                         std::size_t end) const;
    bool needs_rebuild_after(double largest_move2, const std::optional<boundary::PeriodicBox>& box,
                             double wall_move, double radius_growth) const;

    // Wraps positions into the periodic box, sorts particles by cell, rebuilds the pair
    // list and migrates the contact history of pairs that persist. Wall candidates are
    // rebuilt by the caller (wall_candidates.hpp), after this re-sort.
    void rebuild(ParticleStore& particles, const std::optional<boundary::PeriodicBox>& box,
                 PairContacts& pairs);

    // The same build in phases, for ranks that split its search and its carried histories
    // (engine/simulation.cpp): rebuild() is
    //   begin_build; list_pairs(search_part(0 of 1)); carry_histories(every chunk).
    // Saves the histories by ids, wraps and sorts the particles, lays the cell grid.
    void begin_build(ParticleStore& particles, const std::optional<boundary::PeriodicBox>& box,
                     const PairContacts& pairs);
    // The pairs listed from the home cells of part `part` of `parts` (runs of whole cells
    // of about as many particles each), as (first body, partner) word pairs in the order of
    // the search. The parts' words concatenated in part order are those of one part, for any
    // number of parts: each part is searched by as many threads the same way.
    std::vector<std::uint32_t> search_part(const ParticleStore& particles,
                                           const std::optional<boundary::PeriodicBox>& box,
                                           std::size_t part, std::size_t parts) const;
    // The list of every part's pairs (`found`, concatenated in part order): rows, chunks,
    // blocks; no history yet.
    void list_pairs(const ParticleStore& particles, std::span<const std::uint32_t> found,
                    PairContacts& pairs);
    // The saved histories into the chunks c with carries(c) (pair_history_carry.hpp); the
    // rebuild criterion's references taken: the build is complete.
    void carry_histories(const ParticleStore& particles,
                         const std::optional<boundary::PeriodicBox>& box, PairContacts& pairs,
                         const std::function<bool(std::size_t)>& carries);

    std::size_t bytes() const;

    // What the rebuild criterion remembers of the last build (engine/state_archive.hpp);
    // the cell grid is recomputed at every build and needs no saving.
    template <class Io>
    void transfer_state(Io& io) {
        io(builds_);
        reference_positions_.transfer_state(io);
        io(reference_lengths_);
        io(reference_tilt_);
        io(cutoff_);
        io(skin_);
    }

  private:
    void sort_by_cell(ParticleStore& particles, const std::optional<boundary::PeriodicBox>& box);
    void classify_searches(const ParticleStore& particles);
    // Appends the pairs listed from the home cells [cell_begin, cell_end) to `found`.
    void search_cells(const ParticleStore& particles,
                      const std::optional<boundary::PeriodicBox>& box, std::size_t cell_begin,
                      std::size_t cell_end, std::vector<std::uint32_t>& found) const;
    // The first home cell of part `part` of `parts` of the cells [cell_begin, cell_end).
    std::size_t part_cell(std::size_t cell_begin, std::size_t cell_end, std::size_t part,
                          std::size_t parts) const;
    void build_chunks(PairContacts& pairs) const;

    double skin_;
    std::uint32_t block_pairs_;
    std::size_t builds_ = 0;
    ReferencePositions reference_positions_;
    Vec3 reference_lengths_;
    Vec3 reference_tilt_;       // the cell's shape at the last build: H_ref (periodic_box.hpp)
    double cutoff_ = 0.0;       // 2 r_max + skin at the last build
    double cell_target_ = 0.0;  // 2 r + skin for the grid's design radius (cell_size.hpp)
    int max_search_class_ = 1;  // cells the widest search reaches along an axis
    // Cell grid of the last build.
    double cell_size_[3] = {0, 0, 0};
    int cells_[3] = {1, 1, 1};
    Vec3 lower_;
    // Particles of cell c are [start[c], start[c+1]); kept during a build only.
    std::vector<std::uint32_t> cell_start_;
    // How many cells each particle's search reaches along an axis; during a build only.
    std::vector<int> search_class_;
    PairHistoryCarry saved_histories_;  // between begin_build and carry_histories
};

}  // namespace grainlab::neighbor
