#pragma once
// A cell grid for placing spheres of widely different sizes: each sphere is listed in every
// cell its bounding cube touches, so cells can be sized to the typical sphere while a large
// one is still found from any cell it reaches. Two spheres that overlap have bounding cubes
// that share a point, hence a cell: visiting the cells of a query sphere's cube finds every
// sphere it may overlap. (A grid sized to the largest sphere would list hundreds of small
// spheres per cell when the size ratio is 20.) Axes flagged as wrapping span exactly one
// period; the others clamp.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::prep {

class SphereExtentGrid {
  public:
    // Cells of at least `cell_size` over [lo, hi], enlarged when more than `max_cells` would
    // be needed.
    SphereExtentGrid(const Vec3& lo, const Vec3& hi, std::array<bool, 3> wrap, double cell_size,
                     std::size_t max_cells);

    void insert(std::uint32_t index, const Vec3& x, double radius);

    // Separation to - from, by the nearest image along wrapping axes.
    Vec3 separation(const Vec3& from, const Vec3& to) const {
        Vec3 d = to - from;
        for (int a = 0; a < 3; ++a)
            if (wrap_[a]) d[a] -= length_[a] * std::nearbyint(d[a] / length_[a]);
        return d;
    }

    // Calls stop(index) for the spheres listed in the cells that the cube of half-width
    // `radius` around x touches, until it returns true; returns whether it did. A sphere
    // listed in several of those cells is offered once per cell.
    template <class Stop>
    bool any_near(const Vec3& x, double radius, Stop&& stop) const {
        const CellRange r = cells_touched(x, radius);
        for (int k = r.first[2]; k <= r.last[2]; ++k)
            for (int j = r.first[1]; j <= r.last[1]; ++j)
                for (int i = r.first[0]; i <= r.last[0]; ++i)
                    for (std::int64_t e = head_[flat(i, j, k)]; e >= 0;
                         e = entries_[static_cast<std::size_t>(e)].next)
                        if (stop(entries_[static_cast<std::size_t>(e)].sphere)) return true;
        return false;
    }

  private:
    struct CellRange {
        std::array<int, 3> first{}, last{};  // inclusive; wrapping axes may run past the ends
    };
    struct Entry {
        std::uint32_t sphere;
        std::int64_t next;
    };

    CellRange cells_touched(const Vec3& x, double radius) const;
    std::size_t flat(int i, int j, int k) const {
        return (static_cast<std::size_t>(wrapped(k, 2)) * cells_[1] + wrapped(j, 1)) * cells_[0] +
               wrapped(i, 0);
    }
    int wrapped(int c, int axis) const {
        if (!wrap_[axis]) return c;
        return ((c % cells_[axis]) + cells_[axis]) % cells_[axis];
    }

    Vec3 lo_, length_;
    std::array<bool, 3> wrap_;
    std::array<int, 3> cells_{1, 1, 1};
    Vec3 cell_size_;
    std::vector<std::int64_t> head_;
    std::vector<Entry> entries_;
};

}  // namespace grainlab::prep
