#pragma once
// The particle positions of the last neighbour build, which the rebuild criterion measures
// displacements from, in 8 bytes per particle instead of 24: per block of 64 consecutive
// particles a double-precision anchor (the centre of the block's bounding box) and a scale,
// and per particle three 21-bit fixed-point offsets from the anchor in units of that scale,
// packed in one 64-bit word. The scale is the smallest power of two that fits the block's
// largest offset component in +-1,048,575, so a decoded position is anchor + q * scale with an
// exact product: one rounding, whether or not the compiler fuses the multiply-add.
//
// The rounding is half a scale step per component at most: below span / 2,097,150 for a
// block whose bounding box spans `span` (its largest offset is span / 2, its power of two
// under twice the exact scale). Particles are stored cell by cell, so a block lies along a
// few cells or one row of the box: 2e-8 m for the 40 mm rows of the 10,000-grain benchmark.
// (16-bit offsets, 2 B less, rounded to 8e-7 m there; that margin moved the rebuilds of
// small test samples by some steps and so their round-off, which decides whether a barely
// jammed packing rearranges.) The largest distance between a stored and a decoded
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
        offsets_.assign(n, 0);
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
            std::frexp(largest / limit, &exponent);  // largest / limit <= 2^exponent
            blocks_[b] = {anchor, std::ldexp(1.0, exponent)};
            for (std::size_t i = first; i < last; ++i) {
                const Vec3 d = (x[i] - anchor) * (1.0 / blocks_[b].scale);
                offsets_[i] = pack(quantize(d.x), quantize(d.y), quantize(d.z));
                worst = std::max(worst, norm(operator[](i) - x[i]));
            }
        }
        // The norm itself is rounded (a relative 1e-16); the slack covers it many times over.
        error_ = worst * (1.0 + 1e-9);
    }

    std::size_t size() const { return offsets_.size(); }
    Vec3 operator[](std::size_t i) const {
        const std::uint64_t o = offsets_[i];
        const Block& b = blocks_[i / block];
        return b.anchor + b.scale * Vec3{unpack(o, 0), unpack(o, 1), unpack(o, 2)};
    }
    // An upper bound on |decoded - stored| over all particles (m).
    double error() const { return error_; }

    std::size_t bytes() const {
        return blocks_.capacity() * sizeof(Block) + offsets_.capacity() * sizeof(std::uint64_t);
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
    static constexpr std::size_t block = 64;
    static constexpr int bits = 21;
    static constexpr std::int64_t bias = std::int64_t{1} << (bits - 1);  // 1,048,576
    static constexpr double limit = double(bias - 1);
    static constexpr std::uint64_t mask = (std::uint64_t{1} << bits) - 1;

    // Rounds an offset in scale units (within +-limit by the choice of scale) to the nearest
    // integer; a non-finite position, which no criterion can use, gets a bounded value.
    static std::int64_t quantize(double v) {
        const double q = std::nearbyint(v);
        if (std::abs(q) <= limit) return static_cast<std::int64_t>(q);
        return q > 0.0 ? bias - 1 : q < 0.0 ? 1 - bias : 0;
    }
    // Three offsets, each biased into [1, 2^21 - 1], in bits 0-20, 21-41 and 42-62.
    static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
        return std::uint64_t(x + bias) | std::uint64_t(y + bias) << bits |
               std::uint64_t(z + bias) << (2 * bits);
    }
    static double unpack(std::uint64_t word, int axis) {
        return double(std::int64_t((word >> (axis * bits)) & mask) - bias);
    }

    std::vector<Block> blocks_;
    std::vector<std::uint64_t> offsets_;
    double error_ = 0.0;
};

}  // namespace grainlab::neighbor
