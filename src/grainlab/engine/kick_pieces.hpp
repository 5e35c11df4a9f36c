#pragma once
// Which particles each rank kicks (engine/integrator.hpp), and the pieces the kicks' sums
// are cut into so that they come out the same for any number of threads and ranks.
//
// A rank's own particles, the bodies of its own chunks of the pair list (chunk_share.hpp),
// receive every contact force on that rank, so it kicks them alone and shares their motion
// (engine/rank_exchange.hpp). The sums of the kicks (the work of gravity and damping, the
// kinetic energy) are cut at the fixed chunks of fixed_chunk_sum.hpp and again at the pair
// list's chunk bounds: every piece then lies within one rank's particles, each is summed in
// index order, and the pieces are added in piece order on every rank. One process cuts the
// same pieces, so the ledger has the same bits on any number of ranks.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "grainlab/engine/chunk_share.hpp"
#include "grainlab/parallel/rank_team.hpp"

namespace grainlab::engine {

struct KickPieces {
    // Piece q holds the particles [cuts[q], cuts[q + 1]).
    std::vector<std::size_t> cuts{0, 0};
    // Rank r kicks the pieces [first_piece[r], first_piece[r + 1]); empty when every rank
    // kicks every particle (one process, or a list with no chunks to split).
    std::vector<std::size_t> first_piece;
    int rank = 0;

    bool split() const { return !first_piece.empty(); }
    std::size_t pieces() const { return cuts.size() - 1; }
    std::size_t first() const { return split() ? first_piece[rank] : 0; }
    std::size_t last() const { return split() ? first_piece[rank + 1] : pieces(); }
    // This rank's particles, [begin(), end()).
    std::size_t begin() const { return cuts[first()]; }
    std::size_t end() const { return cuts[last()]; }
    // Rank r's particles begin at particle_bound(r), for r = 0 .. ranks.
    std::size_t particle_bound(int r) const { return cuts[first_piece[r]]; }

    // Scratch of the sums: every piece's, and each rank's byte range of them.
    mutable std::vector<std::byte> sums;
    mutable std::vector<std::size_t> byte_first;
};

// The pieces for n particles, the pair list's chunk bounds `first_body` (empty: none) and
// this rank's share of them (`ranks` ranks, the share cut when share.count > 0).
KickPieces kick_pieces(std::size_t n, const std::vector<std::uint32_t>& first_body,
                       const ChunkShare& share, int ranks);

// Sum of `term(i, sum)` over every particle, by pieces: this rank sums its own, and every
// rank's piece sums are shared (Sum: doubles only, with += and a zero default).
template <class Sum, class Term>
Sum piece_sum(const KickPieces& pieces, const parallel::RankTeam& team, const Term& term) {
    const std::size_t first = pieces.first(), last = pieces.last();
    pieces.sums.resize(pieces.pieces() * sizeof(Sum));
    std::byte* const sums = pieces.sums.data();
    // Static, as every particle loop of the step (fixed_chunk_sum.hpp): who sums a piece
    // never changes its sum.
#pragma omp parallel for schedule(static) if (last - first > 1)
    for (std::size_t q = first; q < last; ++q) {
        Sum s{};
        for (std::size_t i = pieces.cuts[q]; i < pieces.cuts[q + 1]; ++i) term(i, s);
        std::memcpy(sums + q * sizeof(Sum), &s, sizeof s);
    }
    if (pieces.split()) {
        pieces.byte_first.resize(pieces.first_piece.size());
        std::transform(pieces.first_piece.begin(), pieces.first_piece.end(),
                       pieces.byte_first.begin(), [](std::size_t q) { return q * sizeof(Sum); });
        team.share_ranges(sums, pieces.byte_first);
    }
    Sum total{};
    for (std::size_t q = 0; q < pieces.pieces(); ++q) {
        Sum s;
        std::memcpy(&s, sums + q * sizeof(Sum), sizeof s);
        total += s;
    }
    return total;
}

}  // namespace grainlab::engine
