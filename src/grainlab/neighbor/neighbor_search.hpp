#pragma once
// Cell-grid neighbour search feeding Verlet lists with a skin. The lists are rebuilt when
// any particle has moved more than half the skin (or a wall and a particle together more
// than the skin) since the last build. At each build particles are sorted by cell for
// memory locality and the contact history is carried over by matching particle ids.
#include <cstdint>
#include <optional>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/neighbor/contact_lists.hpp"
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
    void build_pairs(const ParticleStore& particles,
                     const std::optional<boundary::PeriodicBox>& box, PairContacts& pairs);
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
};

}  // namespace grainlab::neighbor
