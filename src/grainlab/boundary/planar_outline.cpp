#include "grainlab/boundary/planar_outline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "grainlab/core/errors.hpp"

namespace grainlab::boundary {

namespace {

Vec3 in_plane(Vec3 v) {
    v.z = 0.0;
    return v;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// Closest point of segment s to x, and its parameter along s (0 at p, 1 at q).
std::pair<Vec3, double> closest_on_segment(const contact::Segment& s, const Vec3& x) {
    const Vec3 u = s.q - s.p;
    const double t = std::clamp(dot(x - s.p, u) / dot(u, u), 0.0, 1.0);
    return {s.p + u * t, t};
}

}  // namespace

PlanarOutline::PlanarOutline(std::vector<std::vector<Vec3>> polylines,
                             std::vector<OutlineDisc> discs)
    : discs_(std::move(discs)) {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    bounds_lo_ = {infinity, infinity, 0.0};
    bounds_hi_ = {-infinity, -infinity, 0.0};
    const auto extend = [&](const Vec3& x, double r) {
        for (int a = 0; a < 2; ++a) {
            bounds_lo_[a] = std::min(bounds_lo_[a], x[a] - r);
            bounds_hi_[a] = std::max(bounds_hi_[a], x[a] + r);
        }
    };
    for (std::size_t l = 0; l < polylines.size(); ++l) {
        if (polylines[l].size() < 2)
            throw InputError(
                fmt::format("polyline {} has {} point(s); a polyline needs two or more", l,
                            polylines[l].size()));
        for (std::size_t k = 0; k < polylines[l].size(); ++k) {
            if (!finite(polylines[l][k]))
                throw InputError(fmt::format("polyline {}: point {} is not finite", l, k));
            extend(polylines[l][k], 0.0);
        }
    }
    for (std::size_t d = 0; d < discs_.size(); ++d) {
        if (!finite(discs_[d].center) || !(discs_[d].radius > 0.0) ||
            !std::isfinite(discs_[d].radius))
            throw InputError(
                fmt::format("disc {}: a finite centre and a radius above zero, "
                            "found radius {} m",
                            d, discs_[d].radius));
        discs_[d].center = in_plane(discs_[d].center);
        extend(discs_[d].center, discs_[d].radius);
    }
    if (polylines.empty() && discs_.empty())
        throw InputError("an outline needs at least one polyline or one disc");
    const double extent = norm(bounds_hi_ - bounds_lo_);
    for (std::size_t l = 0; l < polylines.size(); ++l) {
        const std::vector<Vec3>& points = polylines[l];
        for (std::size_t k = 0; k + 1 < points.size(); ++k) {
            const contact::Segment s{in_plane(points[k]), in_plane(points[k + 1])};
            const double length = norm(s.q - s.p);
            if (!(length > 1e-12 * extent))
                throw InputError(fmt::format(
                    "polyline {}: segment {} from ({}, {}) m to ({}, {}) m has zero length", l, k,
                    s.p.x, s.p.y, s.q.x, s.q.y));
            segments_.push_back(s);
            normal_.push_back(Vec3{-(s.q.y - s.p.y), s.q.x - s.p.x, 0.0} * (1.0 / length));
            length_.push_back(length);
        }
    }
    link_shared_ends(1e-12 * extent);
    for (const OutlineDisc& d : discs_) length_.push_back(2.0 * std::numbers::pi * d.radius);
    for (const double l : length_) total_length_ += l;
}

void PlanarOutline::link_shared_ends(double tolerance) {
    links_.assign(segments_.size(), {});
    const auto end_point = [&](std::size_t k, int e) {
        return e == 0 ? segments_[k].p : segments_[k].q;
    };
    for (std::size_t k = 0; k < segments_.size(); ++k)
        for (int e = 0; e < 2; ++e)
            for (std::size_t j = k + 1; j < segments_.size(); ++j)
                for (int f = 0; f < 2; ++f) {
                    if (norm(end_point(k, e) - end_point(j, f)) > tolerance) continue;
                    if (links_[k][e].segment >= 0 || links_[j][f].segment >= 0)
                        throw InputError(fmt::format(
                            "three or more segments end at ({}, {}) m: at most two segments may "
                            "share an end point",
                            end_point(k, e).x, end_point(k, e).y));
                    links_[k][e] = {static_cast<std::int64_t>(j), f};
                    links_[j][f] = {static_cast<std::int64_t>(k), e};
                }
}

void PlanarOutline::candidate_features(const Vec3& center, double reach,
                                       std::vector<std::uint32_t>& out) const {
    out.clear();
    const Vec3 c = in_plane(center) - offset_;
    for (std::size_t k = 0; k < segments_.size(); ++k)
        if (norm(closest_on_segment(segments_[k], c).first - c) < reach)
            out.push_back(static_cast<std::uint32_t>(k));
    for (std::size_t d = 0; d < discs_.size(); ++d)
        if (norm(discs_[d].center - c) - discs_[d].radius < reach)
            out.push_back(static_cast<std::uint32_t>(segments_.size() + d));
}

void PlanarOutline::resolve_disc(const Vec3& center, double radius,
                                 std::span<const std::uint32_t> features,
                                 std::vector<OutlineContact>& out) const {
    out.clear();
    const Vec3 c = in_plane(center);
    for (const std::uint32_t f : features) {
        OutlineContact contact;
        contact.feature = f;
        double distance = 0.0;
        if (is_segment(f)) {
            const contact::Segment s = segment(f);
            const auto [foot, t] = closest_on_segment(s, c);
            distance = norm(foot - c);
            contact.normal = distance > 0.0 ? (foot - c) * (1.0 / distance) : normal_[f] * -1.0;
            contact.end = t <= 0.0 ? 0 : (t >= 1.0 ? 1 : -1);
            contact.kind = contact.end < 0 ? OutlineContact::Kind::face : OutlineContact::Kind::end;
            if (!(distance < radius)) continue;
            contact.overlap = radius - distance;
        } else {
            const OutlineDisc d = disc(f);
            distance = norm(d.center - c);
            if (!(distance < radius + d.radius) || !(distance > 0.0)) continue;
            contact.normal = (d.center - c) * (1.0 / distance);
            contact.kind = OutlineContact::Kind::disc;
            contact.overlap = radius + d.radius - distance;
        }
        contact.curvature =
            contact.kind == OutlineContact::Kind::face || !(distance > 0.0) ? 0.0 : 1.0 / distance;
        contact.point = c + contact.normal * (radius - 0.5 * contact.overlap);
        out.push_back(contact);
    }
    drop_shared_vertex_duplicates(out);
}

std::optional<OutlineContact> PlanarOutline::ellipse_feature_contact(
    const contact::Ellipse& ellipse, std::uint32_t f,
    std::optional<double> normal_angle_guess) const {
    OutlineContact contact;
    contact.feature = f;
    std::optional<contact::PlanarContact> found;
    if (is_segment(f)) {
        const contact::Segment s = segment(f);
        found = contact::ellipse_segment_contact(ellipse, s);
        if (!found) return std::nullopt;
        contact.end = found->segment_end;
        contact.kind = contact.end < 0 ? OutlineContact::Kind::face : OutlineContact::Kind::end;
    } else {
        const OutlineDisc d = disc(f);
        found = contact::ellipse_contact(ellipse, {d.center, d.radius, d.radius, 0.0},
                                         normal_angle_guess);
        if (!found) return std::nullopt;
        contact.kind = OutlineContact::Kind::disc;
    }
    contact.normal = found->normal;
    contact.overlap = found->overlap;
    contact.point = found->point;
    return contact;
}

void PlanarOutline::resolve_ellipse(const contact::Ellipse& ellipse,
                                    std::span<const std::uint32_t> features,
                                    std::vector<OutlineContact>& out) const {
    out.clear();
    for (const std::uint32_t f : features)
        if (auto c = ellipse_feature_contact(ellipse, f)) out.push_back(*c);
    drop_shared_vertex_duplicates(out);
}

void PlanarOutline::drop_shared_vertex_duplicates(std::vector<OutlineContact>& out) const {
    const auto contact_of = [&](std::int64_t feature) -> const OutlineContact* {
        for (const OutlineContact& c : out)
            if (static_cast<std::int64_t>(c.feature) == feature) return &c;
        return nullptr;
    };
    drop_.assign(out.size(), 0);
    for (std::size_t n = 0; n < out.size(); ++n) {
        const OutlineContact& c = out[n];
        if (c.kind != OutlineContact::Kind::end) continue;
        const Link& link = links_[c.feature][c.end];
        const OutlineContact* other = link.segment < 0 ? nullptr : contact_of(link.segment);
        if (!other) continue;
        // The other segment touches by its face (the vertex is no minimum), or at the same
        // vertex (one contact, kept by the lower segment).
        if (other->kind == OutlineContact::Kind::face ||
            (other->end == link.end && other->feature < c.feature))
            drop_[n] = 1;
    }
    std::size_t kept = 0;
    for (std::size_t n = 0; n < out.size(); ++n)
        if (!drop_[n]) out[kept++] = out[n];
    out.resize(kept);
}

}  // namespace grainlab::boundary
