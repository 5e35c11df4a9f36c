#pragma once
// The particle positions of the last neighbour build, which the rebuild criterion measures
// displacements from, in 12 bytes per particle instead of 24: single-precision offsets from
// an anchor (a double-precision position) per block of consecutive particles. Particles are
// stored cell by cell, so a block lies along a few cells and its offsets are a few cell
// sizes at most; their rounding is below 1e-7 of that. The largest distance between a stored
// and a decoded position is kept (`error`) and the criterion adds it to every displacement,
// so the check stays conservative: a pair can never come into contact unlisted.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::neighbor {

class ReferencePositions {
  public:
    void store(const std::vector<Vec3>& x) {
        const std::size_t n = x.size();
        anchors_.assign((n + block - 1) / block, Vec3{});
        anchors_.shrink_to_fit();
        offsets_.assign(n, Offset{});
        offsets_.shrink_to_fit();
        double worst = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (i % block == 0) anchors_[i / block] = x[i];
            const Vec3 d = x[i] - anchors_[i / block];
            offsets_[i] = {static_cast<float>(d.x), static_cast<float>(d.y),
                           static_cast<float>(d.z)};
            worst = std::max(worst, norm(operator[](i) - x[i]));
        }
        // The norm itself is rounded (a relative 1e-16); the slack covers it many times over.
        error_ = worst * (1.0 + 1e-9);
    }

    std::size_t size() const { return offsets_.size(); }
    Vec3 operator[](std::size_t i) const {
        const Offset& o = offsets_[i];
        return anchors_[i / block] + Vec3{double(o.x), double(o.y), double(o.z)};
    }
    // An upper bound on |decoded - stored| over all particles (m).
    double error() const { return error_; }

    std::size_t bytes() const {
        return anchors_.capacity() * sizeof(Vec3) + offsets_.capacity() * sizeof(Offset);
    }

    // Exactly what the criterion reads (engine/state_archive.hpp).
    template <class Io>
    void transfer_state(Io& io) {
        io(anchors_);
        io(offsets_);
        io(error_);
    }

  private:
    struct Offset {
        float x, y, z;
    };
    static constexpr std::size_t block = 64;

    std::vector<Vec3> anchors_;
    std::vector<Offset> offsets_;
    double error_ = 0.0;
};

}  // namespace grainlab::neighbor
