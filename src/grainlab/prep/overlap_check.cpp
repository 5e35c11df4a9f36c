#include "grainlab/prep/overlap_check.hpp"

#include <algorithm>
#include <cmath>

#include "grainlab/prep/sphere_grid.hpp"

namespace grainlab::prep {

std::optional<Overlap> find_overlap(const std::vector<Vec3>& positions,
                                    const std::vector<double>& radii,
                                    const std::optional<boundary::PeriodicBox>& box,
                                    double tolerance, const PairOverlap& overlap_of) {
    const std::size_t n = positions.size();
    if (n < 2) return std::nullopt;
    std::vector<Vec3> x(positions);
    std::array<bool, 3> wrap{};
    Vec3 lo = x[0], hi = x[0];
    for (const Vec3& p : x)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
        }
    if (box) {
        for (Vec3& p : x) p = box->wrap(p);
        for (int a = 0; a < 3; ++a)
            if (box->periodic[a]) {
                wrap[a] = true;
                lo[a] = box->origin[a];
                hi[a] = box->origin[a] + box->length[a];
            }
    }
    const double r_max = *std::max_element(radii.begin(), radii.end());
    SphereGrid grid(lo, hi, wrap, 2.0 * r_max, 4 * n + 64);
    for (std::size_t i = 0; i < n; ++i) {
        std::optional<Overlap> found;
        grid.for_each_near(x[i], [&](std::uint32_t j) {
            const Vec3 separation = grid.separation(x[j], x[i]);
            double overlap = radii[i] + radii[j] - norm(separation);
            if (overlap > 0.0 && overlap_of) overlap = overlap_of(j, i, separation);
            if (overlap > tolerance * std::min(radii[i], radii[j]) && (!found || j < found->first))
                found = Overlap{j, i, overlap};
        });
        if (found) return found;
        grid.insert(static_cast<std::uint32_t>(i), x[i]);
    }
    return std::nullopt;
}

}  // namespace grainlab::prep
