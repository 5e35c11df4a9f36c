#pragma once
// A periodic box of fixed size, periodic along any subset of the axes. Pairs that cross a
// periodic face carry an image code (built once per neighbour-list build) so that the force
// loop adds a precomputed shift instead of wrapping coordinates per contact.
#include <array>
#include <cmath>
#include <cstdint>

#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

using ImageCode = std::uint8_t;
inline constexpr ImageCode no_image = 13;  // shift (0, 0, 0)

struct PeriodicBox {
    Vec3 origin;
    Vec3 length;
    std::array<bool, 3> periodic{true, true, true};

    double volume() const { return length.x * length.y * length.z; }

    static ImageCode encode(int sx, int sy, int sz) {
        return static_cast<ImageCode>((sx + 1) + 3 * (sy + 1) + 9 * (sz + 1));
    }

    // Shift to add to particle j's position for image code c.
    Vec3 shift(ImageCode c) const {
        const int sx = c % 3 - 1, sy = (c / 3) % 3 - 1, sz = c / 9 - 1;
        return {sx * length.x, sy * length.y, sz * length.z};
    }

    std::array<Vec3, 27> shift_table() const {
        std::array<Vec3, 27> table;
        for (int c = 0; c < 27; ++c) table[c] = shift(static_cast<ImageCode>(c));
        return table;
    }

    // Maps a point into the primary box along periodic axes.
    Vec3 wrap(Vec3 x) const {
        for (int a = 0; a < 3; ++a) {
            if (!periodic[a]) continue;
            const double s = std::floor((x[a] - origin[a]) / length[a]);
            x[a] -= s * length[a];
            if (x[a] >= origin[a] + length[a]) x[a] -= length[a];  // round-off at the face
        }
        return x;
    }

    // Image of j nearest to i: returns the code and writes the separation xj + shift - xi.
    ImageCode nearest_image(const Vec3& xi, const Vec3& xj, Vec3& separation) const {
        int s[3] = {0, 0, 0};
        separation = xj - xi;
        for (int a = 0; a < 3; ++a) {
            if (!periodic[a]) continue;
            s[a] = -static_cast<int>(std::lround(separation[a] / length[a]));
            separation[a] += s[a] * length[a];
        }
        return encode(s[0], s[1], s[2]);
    }
};

}  // namespace grainlab::boundary
