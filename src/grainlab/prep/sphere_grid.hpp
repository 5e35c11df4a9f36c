#pragma once
// A cell grid for placing and checking spheres in O(N): insert points, then visit the
// points of the cells around a position. Axes flagged as wrapping span exactly one period
// and wrap around; the others clamp, so points outside the span still land in edge cells.
#include <array>
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

class SphereGrid {
  public:
    // Cells over [lo, hi] no smaller than `reach` (the largest centre distance a query must
    // see); cells are enlarged when more than `max_cells` would be needed.
    SphereGrid(const Vec3& lo, const Vec3& hi, std::array<bool, 3> wrap, double reach,
               std::size_t max_cells);

    void insert(std::uint32_t index, const Vec3& x);

    // Separation to - from, by the nearest image along wrapping axes.
    Vec3 separation(const Vec3& from, const Vec3& to) const;

    // Calls f(index) for every point in the cells around x (each point once).
    template <class F>
    void for_each_near(const Vec3& x, F&& f) const {
        const std::array<int, 3> c = cell_of(x);
        std::array<int, 3> first{}, last{};
        for (int a = 0; a < 3; ++a) {
            if (wrap_[a] && cells_[a] < 3) {  // each cell once, not once per offset
                first[a] = 0;
                last[a] = cells_[a] - 1;
            } else if (wrap_[a]) {
                first[a] = c[a] - 1;
                last[a] = c[a] + 1;
            } else {
                first[a] = c[a] > 0 ? c[a] - 1 : 0;
                last[a] = c[a] + 1 < cells_[a] ? c[a] + 1 : cells_[a] - 1;
            }
        }
        for (int i = first[0]; i <= last[0]; ++i)
            for (int j = first[1]; j <= last[1]; ++j)
                for (int k = first[2]; k <= last[2]; ++k) {
                    const std::size_t cell = flat(wrapped(i, 0), wrapped(j, 1), wrapped(k, 2));
                    for (std::int64_t p = head_[cell]; p >= 0;
                         p = next_[static_cast<std::size_t>(p)])
                        f(static_cast<std::uint32_t>(p));
                }
    }

  private:
    std::array<int, 3> cell_of(const Vec3& x) const;
    int wrapped(int c, int axis) const {
        if (!wrap_[axis]) return c;
        return ((c % cells_[axis]) + cells_[axis]) % cells_[axis];
    }
    std::size_t flat(int i, int j, int k) const {
        return (static_cast<std::size_t>(k) * cells_[1] + j) * cells_[0] + i;
    }

    Vec3 lo_, length_;
    std::array<bool, 3> wrap_;
    std::array<int, 3> cells_{1, 1, 1};
    Vec3 cell_size_;
    std::vector<std::int64_t> head_, next_;
};

}  // namespace grainlab::prep
