#include "grainlab/prep/sphere_grid.hpp"

#include <algorithm>
#include <cmath>

namespace grainlab::prep {

SphereGrid::SphereGrid(const Vec3& lo, const Vec3& hi, std::array<bool, 3> wrap, double reach,
                       std::size_t max_cells)
    : lo_(lo), length_(hi - lo), wrap_(wrap) {
    double cell = reach > 0.0 ? reach : 1.0;
    for (;;) {
        double total = 1.0;
        for (int a = 0; a < 3; ++a) {
            // floor() keeps every cell at least `cell` wide, so neighbours are one cell away.
            cells_[a] = std::max(1, static_cast<int>(std::min(1e6, std::floor(length_[a] / cell))));
            total *= cells_[a];
        }
        if (total <= static_cast<double>(std::max<std::size_t>(max_cells, 1))) break;
        cell *= std::max(1.01, std::cbrt(total / static_cast<double>(max_cells)));
    }
    // A flat span (all points in one plane) is one layer of cells of any positive size.
    for (int a = 0; a < 3; ++a) cell_size_[a] = length_[a] > 0.0 ? length_[a] / cells_[a] : 1.0;
    head_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2], -1);
}

std::array<int, 3> SphereGrid::cell_of(const Vec3& x) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
        double t = std::floor((x[a] - lo_[a]) / cell_size_[a]);
        if (!std::isfinite(t)) t = t > 0 ? cells_[a] - 1 : 0;  // far away or not a number
        if (wrap_[a]) {
            t = std::fmod(t, static_cast<double>(cells_[a]));
            if (t < 0) t += cells_[a];
        }
        c[a] = static_cast<int>(std::clamp(t, 0.0, static_cast<double>(cells_[a] - 1)));
    }
    return c;
}

void SphereGrid::insert(std::uint32_t index, const Vec3& x) {
    if (next_.size() <= index) next_.resize(static_cast<std::size_t>(index) + 1, -1);
    const auto c = cell_of(x);
    const std::size_t cell = flat(c[0], c[1], c[2]);
    next_[index] = head_[cell];
    head_[cell] = index;
}

Vec3 SphereGrid::separation(const Vec3& from, const Vec3& to) const {
    Vec3 d = to - from;
    for (int a = 0; a < 3; ++a)
        if (wrap_[a]) d[a] -= length_[a] * std::nearbyint(d[a] / length_[a]);
    return d;
}

}  // namespace grainlab::prep
