#pragma once
// The particle positions of the last neighbour build, which the rebuild criterion measures
// displacements from, in 6 bytes per particle instead of 24: per block of 64 consecutive
// particles a double-precision anchor (the centre of the block's bounding box) and a scale,
// and per particle three 16-bit fixed-point offsets from the anchor in units of that scale.
// The scale is the smallest power of two that fits the block's largest offset component in
// +-32767, so a decoded position is anchor + q * scale with an exact product: one rounding,
// whether or not the compiler fuses the multiply-add.
//
// The rounding is half a scale step per component at most: below span / 65534 for a block
// whose bounding box spans `span` (its largest offset is span / 2, its power of two under
// twice the exact scale). Particles are stored cell by cell, so a block lies along a few cells and the rounding is a
// few nanometres to a micrometre for millimetre grains; a block that spans a whole row of a
// large box rounds more coarsely. The largest distance between a stored and a decoded
// position is kept (`error`) and the criterion adds it to every displacement, so the check
// stays conservative whatever the span: a coarse block only makes rebuilds come earlier,
// and a pair can never come into contact unlisted.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::neighbor {

class ReferencePositions {
  public:
    void store(const std::vector<Vec3>& x) {
        const std::size_t n = x.size();
        blocks_.assign((n + block - 1) / block, Block{});
        blocks_.shrink_to_fit();
        offsets_.assign(n, Offset{});
        offsets_.shrink_to_fit();
        double worst = 0.0;
        for (std::size_t b = 0; b < blocks_.size(); ++b) {
            const std::size_t first = b * block, last = std::min(n, first + block);
            Vec3 lo = x[first], hi = x[first];
            for (std::size_t i = first; i < last; ++i) {
                lo = {std::min(lo.x, x[i].x), std::min(lo.y, x[i].y), std::min(lo.z, x[i].z)};
                hi = {std::max(hi.x, x[i].x), std::max(hi.y, x[i].y), std::max(hi.z, x[i].z)};
            }
            const Vec3 anchor = 0.5 * (lo + hi);
            double largest = 0.0;
            for (std::size_t i = first; i < last; ++i) {
                const Vec3 d = x[i] - anchor;
                largest = std::max({largest, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
            }
            int exponent = 0;
            std::frexp(largest / 32767.0, &exponent);  // largest / 32767 <= 2^exponent
            blocks_[b] = {anchor, std::ldexp(1.0, exponent)};
            for (std::size_t i = first; i < last; ++i) {
                const Vec3 d = (x[i] - anchor) * (1.0 / blocks_[b].scale);
                offsets_[i] = {quantize(d.x), quantize(d.y), quantize(d.z)};
                worst = std::max(worst, norm(operator[](i) - x[i]));
            }
        }
        // The norm itself is rounded (a relative 1e-16); the slack covers it many times over.
        error_ = worst * (1.0 + 1e-9);
    }

    std::size_t size() const { return offsets_.size(); }
    Vec3 operator[](std::size_t i) const {
        const Offset& o = offsets_[i];
        const Block& b = blocks_[i / block];
        return b.anchor + b.scale * Vec3{double(o.x), double(o.y), double(o.z)};
    }
    // An upper bound on |decoded - stored| over all particles (m).
    double error() const { return error_; }

    std::size_t bytes() const {
        return blocks_.capacity() * sizeof(Block) + offsets_.capacity() * sizeof(Offset);
    }

    // Exactly what the criterion reads (engine/state_archive.hpp).
    template <class Io>
    void transfer_state(Io& io) {
        io(blocks_);
        io(offsets_);
        io(error_);
        if constexpr (Io::reading)
            if (blocks_.size() != (offsets_.size() + block - 1) / block)
                io.fail("its reference positions disagree with their blocks");
    }

  private:
    struct Block {
        Vec3 anchor;
        double scale = 1.0;  // a power of two (m)
    };
    struct Offset {
        std::int16_t x, y, z;
    };
    static constexpr std::size_t block = 64;

    // Rounds an offset in scale units (within +-32767 by the choice of scale) to the nearest
    // integer; a non-finite position, which no criterion can use, gets a bounded value.
    static std::int16_t quantize(double v) {
        const double q = std::nearbyint(v);
        if (std::abs(q) <= 32767.0) return static_cast<std::int16_t>(q);
        return q > 0.0 ? 32767 : q < 0.0 ? -32767 : 0;
    }

    std::vector<Block> blocks_;
    std::vector<Offset> offsets_;
    double error_ = 0.0;
};

}  // namespace grainlab::neighbor
