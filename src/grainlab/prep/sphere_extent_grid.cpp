#include "grainlab/prep/sphere_extent_grid.hpp"

#include <algorithm>

namespace grainlab::prep {

SphereExtentGrid::SphereExtentGrid(const Vec3& lo, const Vec3& hi, std::array<bool, 3> wrap,
                                   double cell_size, std::size_t max_cells)
    : lo_(lo), length_(hi - lo), wrap_(wrap) {
    double cell = cell_size > 0.0 ? cell_size : 1.0;
    const double cap = static_cast<double>(std::max<std::size_t>(max_cells, 1));
    for (;;) {
        double total = 1.0;
        for (int a = 0; a < 3; ++a) {
            cells_[a] = std::max(1, static_cast<int>(std::min(1e6, std::floor(length_[a] / cell))));
            total *= cells_[a];
        }
        if (total <= cap) break;
        cell *= std::max(1.01, std::cbrt(total / cap));
    }
    for (int a = 0; a < 3; ++a) cell_size_[a] = length_[a] > 0.0 ? length_[a] / cells_[a] : 1.0;
    head_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2], -1);
}

SphereExtentGrid::CellRange SphereExtentGrid::cells_touched(const Vec3& x, double radius) const {
    CellRange r;
    for (int a = 0; a < 3; ++a) {
        const double n = cells_[a];
        // Clamped well outside the grid before the conversion to int, whatever x is.
        const auto cell_index = [&](double coordinate) {
            return static_cast<int>(
                std::clamp(std::floor((coordinate - lo_[a]) / cell_size_[a]), -2.0 * n, 3.0 * n));
        };
        int first = cell_index(x[a] - radius), last = cell_index(x[a] + radius);
        if (wrap_[a] && last - first + 1 >= cells_[a]) {
            first = 0;  // the cube spans the whole period: every cell once
            last = cells_[a] - 1;
        } else if (!wrap_[a]) {
            first = std::clamp(first, 0, cells_[a] - 1);
            last = std::clamp(last, 0, cells_[a] - 1);
        }
        r.first[a] = first;
        r.last[a] = last;
    }
    return r;
}

void SphereExtentGrid::insert(std::uint32_t index, const Vec3& x, double radius) {
    const CellRange r = cells_touched(x, radius);
    for (int k = r.first[2]; k <= r.last[2]; ++k)
        for (int j = r.first[1]; j <= r.last[1]; ++j)
            for (int i = r.first[0]; i <= r.last[0]; ++i) {
                const std::size_t cell = flat(i, j, k);
                entries_.push_back({index, head_[cell]});
                head_[cell] = static_cast<std::int64_t>(entries_.size()) - 1;
            }
}

}  // namespace grainlab::prep
