#pragma once
// A periodic box, periodic along any subset of the axes, possibly tilted (triclinic, the
// LAMMPS convention): its edge vectors are the columns of the upper-triangular matrix
//   H = [[lx, xy, xz], [0, ly, yz], [0, 0, lz]],   a = (lx, 0, 0), b = (xy, ly, 0),
//   c = (xz, yz, lz),
// so a point is x = origin + H s with s its fractional coordinates, and the image of code
// (sx, sy, sz) is shifted by sx a + sy b + sz c. A tilt joins two periodic axes only.
// Pairs that cross a periodic face carry an image code (built once per neighbour-list
// build) so that the force loop adds a precomputed shift instead of wrapping coordinates per
// contact.
#include <array>
#include <cmath>
#include <cstdint>

#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

using ImageCode = std::uint8_t;
inline constexpr ImageCode no_image = 13;  // shift (0, 0, 0)

struct PeriodicBox {
    Vec3 origin;
    Vec3 length;  // lx, ly, lz: the diagonal of H
    std::array<bool, 3> periodic{true, true, true};
    Vec3 tilt{};  // xy, xz, yz: the off-diagonal of H (m)

    double volume() const { return length.x * length.y * length.z; }
    bool tilted() const { return tilt != Vec3{}; }

    static ImageCode encode(int sx, int sy, int sz) {
        return static_cast<ImageCode>((sx + 1) + 3 * (sy + 1) + 9 * (sz + 1));
    }

    // H s: the Cartesian vector of fractional coordinates s.
    Vec3 cartesian(const Vec3& s) const {
        return {length.x * s.x + tilt.x * s.y + tilt.y * s.z, length.y * s.y + tilt.z * s.z,
                length.z * s.z};
    }
    // H^-1 d by back substitution: the fractional coordinates of the vector d.
    Vec3 fractional(const Vec3& d) const {
        const double sz = d.z / length.z;
        const double sy = (d.y - tilt.z * sz) / length.y;
        return {(d.x - tilt.x * sy - tilt.y * sz) / length.x, sy, sz};
    }

    // Shift to add to particle j's position for image code c.
    Vec3 shift(ImageCode c) const {
        const int sx = c % 3 - 1, sy = (c / 3) % 3 - 1, sz = c / 9 - 1;
        if (!tilted()) return {sx * length.x, sy * length.y, sz * length.z};
        return cartesian({double(sx), double(sy), double(sz)});
    }

    std::array<Vec3, 27> shift_table() const {
        std::array<Vec3, 27> table;
        for (int c = 0; c < 27; ++c) table[c] = shift(static_cast<ImageCode>(c));
        return table;
    }

    // Distance between the two faces of the cell normal to the reciprocal vector of axis a,
    // V / |cross of the other two edges|: a sphere of diameter w fits between them, and two
    // points closer than w / 2 differ by less than 1/2 in every fractional coordinate.
    double perpendicular_width(int a) const {
        const double lx = length.x, ly = length.y, lz = length.z;
        const double xy = tilt.x, xz = tilt.y, yz = tilt.z;
        if (a == 2) return lz;                                      // |a x b| = lx ly
        if (a == 1) return ly * lz / std::sqrt(lz * lz + yz * yz);  // |c x a| = lx sqrt(lz²+yz²)
        const double cross_y = xy * lz, cross_z = xy * yz - ly * xz;  // b x c = (ly lz, -xy lz, .)
        return lx * ly * lz / std::sqrt(ly * lz * ly * lz + cross_y * cross_y + cross_z * cross_z);
    }

    // Maps a point into the primary cell along periodic axes (fractional coordinates in
    // [0, 1)), axis z first: the c edge moves x and y too, b moves x.
    Vec3 wrap(Vec3 x) const {
        if (!tilted()) {
            for (int a = 0; a < 3; ++a) {
                if (!periodic[a]) continue;
                const double s = std::floor((x[a] - origin[a]) / length[a]);
                x[a] -= s * length[a];
                if (x[a] >= origin[a] + length[a]) x[a] -= length[a];  // round-off at the face
            }
            return x;
        }
        for (int a = 2; a >= 0; --a) {
            if (!periodic[a]) continue;
            const double s = fractional(x - origin)[a];
            x -= edge(a) * std::floor(s);  // changes the fractional coordinate a only
            if (fractional(x - origin)[a] >= 1.0) x -= edge(a);
        }
        return x;
    }

    // Image of j nearest to i: returns the code and writes the separation xj + shift - xi.
    // Rounding the fractional separation gives the nearest image of any pair closer than half
    // the smallest perpendicular width, the only pairs the neighbour search looks for.
    ImageCode nearest_image(const Vec3& xi, const Vec3& xj, Vec3& separation) const {
        int s[3] = {0, 0, 0};
        separation = xj - xi;
        if (!tilted()) {
            for (int a = 0; a < 3; ++a) {
                if (!periodic[a]) continue;
                s[a] = -static_cast<int>(std::lround(separation[a] / length[a]));
                separation[a] += s[a] * length[a];
            }
            return encode(s[0], s[1], s[2]);
        }
        const Vec3 f = fractional(separation);
        for (int a = 0; a < 3; ++a)
            if (periodic[a]) s[a] = -static_cast<int>(std::lround(f[a]));
        separation += cartesian({double(s[0]), double(s[1]), double(s[2])});
        return encode(s[0], s[1], s[2]);
    }

    // Edge vector of axis a (a column of H).
    Vec3 edge(int a) const {
        if (a == 0) return {length.x, 0.0, 0.0};
        if (a == 1) return {tilt.x, length.y, 0.0};
        return {tilt.y, tilt.z, length.z};
    }

    // Replaces a tilt beyond half its edge by the equivalent lattice (as LAMMPS's flip):
    // yz by c - k b (which changes xz too), then xz by c - k a, xy by b - k a. The periodic
    // lattice, and so every force, is unchanged; the image codes are not, so the caller must
    // rebuild its lists. Returns whether the cell changed.
    bool reduce_tilt() {
        bool changed = false;
        auto reduce = [&](double& value, double edge_length, double* coupled, double coupled_by) {
            if (!(std::abs(value) > 0.5 * edge_length)) return;
            const double k = std::round(value / edge_length);
            value -= k * edge_length;
            if (coupled) *coupled -= k * coupled_by;
            changed = true;
        };
        reduce(tilt.z, length.y, &tilt.y, tilt.x);  // yz: c -= k b
        reduce(tilt.y, length.x, nullptr, 0.0);     // xz: c -= k a
        reduce(tilt.x, length.x, nullptr, 0.0);     // xy: b -= k a
        return changed;
    }
};

}  // namespace grainlab::boundary
