#include "grainlab/prep/ellipse_rows.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "grainlab/core/errors.hpp"
#include "grainlab/prep/random_stream.hpp"

namespace grainlab::prep {

std::vector<PlacedBody> place_in_rows(const RowsRequest& q) {
    const double pitch = 2.0 * q.bounding_radius * (1.0 + q.gap);
    const double width = q.region_max.x - q.region_min.x;
    const double height = q.region_max.y - q.region_min.y;
    const auto per_row = static_cast<std::size_t>(std::floor(width / pitch));
    const auto rows = static_cast<std::size_t>(std::floor(height / pitch));
    if (per_row * rows < q.count)
        throw InputError(fmt::format(
            "{} bodies in rows of pitch {:.6g} m (their bounding diameter and a gap of {:.3g} "
            "of it): the region of {:.6g} m by {:.6g} m holds {} ({} rows of {}); enlarge the "
            "region or place fewer",
            q.count, pitch, q.gap, width, height, per_row * rows, rows, per_row));
    // The rows centred across the width.
    const double margin = 0.5 * (width - pitch * static_cast<double>(per_row));
    RandomStream random(q.seed);
    std::vector<PlacedBody> bodies;
    bodies.reserve(q.count);
    for (std::size_t k = 0; k < q.count; ++k) {
        const auto row = static_cast<double>(k / per_row),
                   column = static_cast<double>(k % per_row);
        bodies.push_back({{q.region_min.x + margin + (column + 0.5) * pitch,
                           q.region_min.y + (row + 0.5) * pitch, 0.0},
                          random.uniform(0.0, std::numbers::pi)});
    }
    return bodies;
}

}  // namespace grainlab::prep
