#include "grainlab/analysis/deposit_density.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace grainlab::analysis {

double disc_area_below(double t) {
    if (t <= -1.0) return 0.0;
    if (t >= 1.0) return 1.0;
    return (t * std::sqrt(1.0 - t * t) + std::asin(t) + 0.5 * std::numbers::pi) / std::numbers::pi;
}

std::optional<DepositDensity> deposit_density(const ParticleStore& p, const MoldSection& mold,
                                              std::size_t heights) {
    struct Body {
        double y, half_height, area;
    };
    std::vector<Body> bodies;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& x = p.position[i];
        if (!(x.x > mold.left && x.x < mold.right && x.y > mold.floor && x.y < mold.top)) continue;
        const double a = p.radius[i], b = p.ellipses() ? p.semi_minor[i] : a;
        const double phi = p.ellipses() ? p.orientation[i] : 0.0;
        const double s = std::sin(phi), c = std::cos(phi);
        bodies.push_back(
            {x.y - mold.floor, std::sqrt(a * a * s * s + b * b * c * c), std::numbers::pi * a * b});
    }
    if (bodies.size() < 2) return std::nullopt;
    std::sort(bodies.begin(), bodies.end(), [](const Body& l, const Body& r) { return l.y < r.y; });
    const std::size_t centre = bodies.size() / 2;
    const std::size_t last = std::min(bodies.size(), centre + 1 + heights);
    const double width = mold.right - mold.left;
    DepositDensity d;
    d.particles = bodies.size();
    d.median_height = bodies[centre].y;
    double sum = 0.0;
    for (std::size_t k = centre + 1; k < last; ++k) {
        const double h = bodies[k].y;
        double area = 0.0;
        for (const Body& body : bodies)
            area += body.area * disc_area_below((h - body.y) / body.half_height);
        sum += area / (width * h);
        ++d.heights;
    }
    if (d.heights == 0) return std::nullopt;
    d.solids_fraction = sum / static_cast<double>(d.heights);
    return d;
}

}  // namespace grainlab::analysis
