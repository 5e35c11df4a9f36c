#include "grainlab/contact/ellipse_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace grainlab::contact {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// The overlap along direction theta and its first two derivatives in theta.
struct Overlap {
    double g = 0.0, slope = 0.0, curvature = 0.0;
};

// The shape matrix M = R diag(a^2, b^2) R^T of an ellipse, as its three entries.
struct Shape {
    double xx, yy, xy;
    explicit Shape(const Ellipse& e) {
        const double c = std::cos(e.angle), s = std::sin(e.angle);
        const double a2 = e.a * e.a, b2 = e.b * e.b;
        xx = a2 * c * c + b2 * s * s;
        yy = a2 * s * s + b2 * c * c;
        xy = (a2 - b2) * c * s;
    }
    double quadratic(double ux, double uy, double vx, double vy) const {
        return ux * (xx * vx + xy * vy) + uy * (xy * vx + yy * vy);
    }
};

// The support function h(theta) = sqrt(n^T M n) of one ellipse and its derivatives, with
// n = (cos, sin) and t = dn/dtheta = (-sin, cos): q = n^T M n, q' = 2 n^T M t,
// q'' = 2 (t^T M t - n^T M n); h' = q' / 2h, h'' = q'' / 2h - q'^2 / 4h^3.
void add_support(const Shape& m, double c, double s, Overlap& o) {
    const double q = m.quadratic(c, s, c, s);
    const double q1 = 2.0 * m.quadratic(c, s, -s, c);
    const double q2 = 2.0 * (m.quadratic(-s, c, -s, c) - q);
    const double h = std::sqrt(q);
    o.g += h;
    o.slope += q1 / (2.0 * h);
    o.curvature += q2 / (2.0 * h) - q1 * q1 / (4.0 * h * h * h);
}

// g(theta) = sum of the support functions - n . d, d from the first body to the second.
struct PairOverlap {
    std::array<Shape, 2> shapes;
    int bodies;  // 1: an ellipse against a point, 2: two ellipses
    double dx, dy;
    Overlap operator()(double theta) const { return at(std::cos(theta), std::sin(theta)); }
    // At the direction (c, s) = (cos theta, sin theta).
    Overlap at(double c, double s) const {
        Overlap o;
        for (int k = 0; k < bodies; ++k) add_support(shapes[k], c, s, o);
        o.g -= c * dx + s * dy;
        o.slope -= -s * dx + c * dy;
        o.curvature += c * dx + s * dy;
        return o;
    }
};

struct Minimum {
    double theta = 0.0, g = 0.0;
};

// The minimum of f in [lo, hi] (a bracket about a sampled minimum) by Newton's method on
// f' = 0, bisecting wherever a step leaves the bracket or f'' <= 0. `ends`: lo and hi are
// also the ends of an arc, where the minimum may lie instead.
template <class F>
Minimum refine(const F& f, double theta, double lo, double hi, bool ends) {
    const double first = lo, last = hi;
    for (int iteration = 0; iteration < 60; ++iteration) {
        const Overlap o = f(theta);
        if (o.slope > 0.0) hi = theta;
        else lo = theta;
        const bool newton = o.curvature > 0.0;
        double next = newton ? theta - o.slope / o.curvature : 0.5 * (lo + hi);
        // Converged when the Newton step is below the tolerance: tested before the bracket,
        // since a step below theta's last digit leaves next on the bracket's end.
        if (newton && std::abs(next - theta) < 1e-14 * (1.0 + std::abs(theta))) {
            if (next > lo && next < hi) theta = next;
            break;
        }
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        theta = next;
        if (hi - lo < 1e-15) break;
    }
    Minimum m{theta, f(theta).g};
    if (ends)
        for (double end : {first, last}) {
            const double g = f(end).g;
            if (g < m.g) m = {end, g};
        }
    return m;
}

constexpr int cold_samples = 24;
constexpr double sample_step = two_pi / cold_samples;  // also pi / (cold_samples / 2)

// (cos, sin) of k sample steps, k = 0 .. cold_samples.
const std::array<std::pair<double, double>, cold_samples + 1> sample_turns = [] {
    std::array<std::pair<double, double>, cold_samples + 1> t{};
    for (int k = 0; k <= cold_samples; ++k)
        t[k] = {std::cos(k * sample_step), std::sin(k * sample_step)};
    return t;
}();

// The minimum of f over the arc [start, start + span] (span = 2 pi: the whole circle, which
// has no ends): `samples` directions, the two lowest sampled local minima refined. A sample
// at or below 0 is a separating direction (the bodies are apart): it is returned at once.
template <class F>
Minimum minimise(const F& f, double start, double span, int samples) {
    const bool circle = span >= two_pi;
    const int n = circle ? samples : samples + 1;  // an arc samples both of its ends
    const double step = span / samples;
    std::array<double, 65> g{};
    // The sampled directions turned from (cos, sin)(start) by the table's multiples of the
    // step, when the step is the table's, rather than a sine and cosine each.
    const bool tabled = step == sample_step && n <= static_cast<int>(sample_turns.size());
    const double c0 = std::cos(start), s0 = std::sin(start);
    for (int k = 0; k < n; ++k) {
        if (tabled) {
            const auto [ck, sk] = sample_turns[k];
            g[k] = f.at(c0 * ck - s0 * sk, s0 * ck + c0 * sk).g;
        } else {
            g[k] = f(start + k * step).g;
        }
        if (!(g[k] > 0.0)) return {start + k * step, g[k]};
    }
    // The two lowest samples no higher than their neighbours (an arc's end has one).
    int best[2] = {-1, -1};
    for (int k = 0; k < n; ++k) {
        const int before = circle ? (k + n - 1) % n : std::max(k - 1, 0);
        const int after = circle ? (k + 1) % n : std::min(k + 1, n - 1);
        if (g[k] > g[before] || g[k] > g[after]) continue;
        if (best[0] < 0 || g[k] < g[best[0]]) {
            best[1] = best[0];
            best[0] = k;
        } else if (best[1] < 0 || g[k] < g[best[1]]) {
            best[1] = k;
        }
    }
    Minimum m{0.0, std::numeric_limits<double>::infinity()};
    for (int k : best) {
        if (k < 0) continue;
        const double sampled = start + k * step;
        const bool at_end = !circle && (k == 0 || k == n - 1);
        const double lo = circle || k > 0 ? sampled - step : sampled;
        const double hi = circle || k < n - 1 ? sampled + step : sampled;
        // Newton starts from the vertex of the parabola through the sample and its two
        // neighbours, a few steps closer than the sample (the same minimum, found sooner).
        double theta = sampled;
        if (!at_end) {
            const double before = g[(k + n - 1) % n], after = g[(k + 1) % n];
            const double bend = before - 2.0 * g[k] + after;
            if (bend > 0.0) theta = std::clamp(sampled + 0.5 * step * (before - after) / bend, lo, hi);
        }
        const Minimum r = refine(f, theta, lo, hi, at_end);
        if (r.g < m.g) m = r;
    }
    return m;
}

PairOverlap pair_overlap(const Ellipse& first, const Ellipse& second) {
    return {{Shape(first), Shape(second)},
            2,
            second.center.x - first.center.x,
            second.center.y - first.center.y};
}

Vec3 direction(double theta) { return {std::cos(theta), std::sin(theta), 0.0}; }

}  // namespace

double support_distance(const Ellipse& e, const Vec3& n) {
    const Shape m(e);
    return std::sqrt(m.quadratic(n.x, n.y, n.x, n.y));
}

Vec3 support_point(const Ellipse& e, const Vec3& n) {
    const Shape m(e);
    const double h = std::sqrt(m.quadratic(n.x, n.y, n.x, n.y));
    return {e.center.x + (m.xx * n.x + m.xy * n.y) / h, e.center.y + (m.xy * n.x + m.yy * n.y) / h,
            0.0};
}

double ellipse_overlap_near(const Ellipse& first, const Ellipse& second, double normal_angle) {
    const double step = two_pi / cold_samples;
    return refine(pair_overlap(first, second), normal_angle, normal_angle - step,
                  normal_angle + step, true)
        .g;
}

double ellipse_point_overlap_near(const Ellipse& ellipse, const Vec3& point, double normal_angle) {
    const PairOverlap f{{Shape(ellipse), Shape(ellipse)},
                        1,
                        point.x - ellipse.center.x,
                        point.y - ellipse.center.y};
    const double step = two_pi / cold_samples;
    return refine(f, normal_angle, normal_angle - step, normal_angle + step, true).g;
}

std::optional<PlanarContact> ellipse_contact(const Ellipse& first, const Ellipse& second,
                                             std::optional<double> normal_angle_guess) {
    const double dx = second.center.x - first.center.x, dy = second.center.y - first.center.y;
    const double reach = std::max(first.a, first.b) + std::max(second.a, second.b);
    if (dx * dx + dy * dy >= reach * reach) return std::nullopt;  // the bounding discs apart
    const PairOverlap f = pair_overlap(first, second);
    Minimum m;
    bool found = false;
    if (normal_angle_guess) {
        // From the last step's normal: a minimum within a twelfth of a turn is the one the
        // contact had, unless the bracket's ends are lower (then search afresh).
        const double step = two_pi / cold_samples, theta = *normal_angle_guess;
        const Minimum r = refine(f, theta, theta - step, theta + step, false);
        found = r.g <= f(theta - step).g && r.g <= f(theta + step).g;
        m = r;
    }
    if (!found) m = minimise(f, 0.0, two_pi, cold_samples);
    if (!(m.g > 0.0)) return std::nullopt;
    const Vec3 n = direction(m.theta);
    const Vec3 deepest_first = support_point(first, n), deepest_second = support_point(second, -n);
    return PlanarContact{m.g, n, 0.5 * (deepest_first + deepest_second),
                         std::remainder(m.theta, two_pi), -1};
}

std::optional<PlanarContact> ellipse_segment_contact(const Ellipse& ellipse,
                                                     const Segment& segment) {
    const double ux = segment.q.x - segment.p.x, uy = segment.q.y - segment.p.y;
    const double half_length = 0.5 * std::hypot(ux, uy);
    const Vec3 middle = 0.5 * (segment.p + segment.q);
    const double reach = std::max(ellipse.a, ellipse.b) + half_length;
    const double cx = middle.x - ellipse.center.x, cy = middle.y - ellipse.center.y;
    if (cx * cx + cy * cy >= reach * reach) return std::nullopt;
    // Where n . (q - p) >= 0 end point p is the segment's support in -n, elsewhere q: on
    // each half circle g is the overlap of the ellipse with that end point alone.
    const double along = std::atan2(uy, ux);
    Minimum m{0.0, std::numeric_limits<double>::infinity()};
    for (const Vec3* end : {&segment.p, &segment.q}) {
        const PairOverlap f{{Shape(ellipse), Shape(ellipse)},
                            1,
                            end->x - ellipse.center.x,
                            end->y - ellipse.center.y};
        const double start = end == &segment.p ? along - 0.5 * std::numbers::pi
                                               : along + 0.5 * std::numbers::pi;
        const Minimum r = minimise(f, start, std::numbers::pi, cold_samples / 2);
        if (r.g < m.g) m = r;
    }
    if (!(m.g > 0.0)) return std::nullopt;
    const Vec3 n = direction(m.theta);
    // The segment's deepest point in the ellipse: its support in -n, the nearer end point
    // along n, or the foot on the segment of the ellipse's deepest point at a face contact.
    const Vec3 deepest_ellipse = support_point(ellipse, n);
    const double to_p = dot(segment.p - deepest_ellipse, n), to_q = dot(segment.q - deepest_ellipse, n);
    int end = to_p < to_q ? 0 : 1;
    Vec3 deepest_segment = end == 0 ? segment.p : segment.q;
    if (std::abs(to_p - to_q) <= 1e-12 * half_length) {  // the face: both ends equally deep
        end = -1;
        deepest_segment = deepest_ellipse + n * to_p;
    }
    return PlanarContact{m.g, n, 0.5 * (deepest_ellipse + deepest_segment),
                         std::remainder(m.theta, two_pi), end};
}

}  // namespace grainlab::contact
