#include "grainlab/engine/kick_pieces.hpp"

#include "grainlab/engine/fixed_chunk_sum.hpp"

namespace grainlab::engine {

KickPieces kick_pieces(std::size_t n, const std::vector<std::uint32_t>& first_body,
                       const ChunkShare& share, int ranks) {
    KickPieces pieces;
    pieces.rank = share.rank;
    pieces.cuts.clear();
    const std::size_t chunk = fixed_chunk_length(n);
    for (std::size_t i = 0; i < n; i += chunk) pieces.cuts.push_back(i);
    pieces.cuts.insert(pieces.cuts.end(), first_body.begin(), first_body.end());
    pieces.cuts.push_back(n);
    std::sort(pieces.cuts.begin(), pieces.cuts.end());
    pieces.cuts.erase(std::unique(pieces.cuts.begin(), pieces.cuts.end()), pieces.cuts.end());
    if (pieces.cuts.size() == 1) pieces.cuts.push_back(n);  // no particles: one empty piece
    if (ranks == 1 || share.count == 0 || first_body.empty()) return pieces;
    pieces.first_piece.resize(static_cast<std::size_t>(ranks) + 1);
    for (int r = 0; r <= ranks; ++r) {
        const std::size_t body = first_body[share.first_chunk[r]];
        pieces.first_piece[r] = static_cast<std::size_t>(
            std::lower_bound(pieces.cuts.begin(), pieces.cuts.end(), body) - pieces.cuts.begin());
    }
    pieces.first_piece.front() = 0;
    pieces.first_piece.back() = pieces.pieces();
    return pieces;
}

}  // namespace grainlab::engine
