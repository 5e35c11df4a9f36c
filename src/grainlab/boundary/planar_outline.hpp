#pragma once
// A rigid obstacle of the plane made of line segments and fixed discs (paper 003's hopper,
// plug and mold are segments, its sieve wires discs): the shape of a mesh wall in 2D
// (mesh_wall.hpp), as triangles are in 3D. It answers the questions the force loop asks of a
// shape made of features: which features are near a particle, and which contacts a disc or an
// ellipse has with them, each physical contact reported once.
//
// Features: the segments of the polylines in order, then the discs. Segments share an end
// point (a vertex) where it coincides, to 1e-12 of the outline's extent, with the end of
// another segment: consecutive ones of a polyline, the first and last of a closed one, and
// polylines that meet end to end (at most two ends at a vertex: a third is refused). Contacts
// are two-sided: a particle touches a segment from either side. The left of a segment's
// direction of travel is its face normal (for a flat outline normal to an axis, the side the
// sample is on: aligned_face()). The outline lies in the plane: its motion along z is
// ignored.
//
// One contact per local minimum of the distance to the outline:
//  - a disc touches a segment at its closest point (exact), an ellipse by the penetration
//    depth of the pair (contact/ellipse_geometry.hpp); a contact whose deepest point on the
//    segment is an end point is an end contact;
//  - an end contact at a vertex that the neighbouring segment also touches by its face is not
//    a minimum (a particle beside a convex corner, or on a straight joint, touches the face)
//    and is dropped; two end contacts at one vertex are one, kept by the lower segment;
//  - a particle in a concave corner keeps one face contact per side.
// A fixed disc is touched as a disc of infinite mass (its overlap exact for a disc, by the
// pair's penetration depth for an ellipse).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "grainlab/contact/ellipse_geometry.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

struct OutlineDisc {
    Vec3 center;  // z ignored
    double radius = 0.0;
};

struct OutlineContact {
    enum class Kind { face, end, disc };
    std::uint32_t feature = 0;
    Kind kind = Kind::face;
    Vec3 normal;           // unit, in the plane, from the particle towards the obstacle
    double overlap = 0.0;  // m, > 0
    // For an ellipse: midway between the two bodies' deepest points (the lever's end).
    Vec3 point;
    // A disc's: 1 / its centre's distance from the touched feature's centre of curvature (an
    // end point, a fixed disc's centre), the rate the normal turns per unit of tangential
    // motion; 0 for a face, and for an ellipse (whose frame term is found again instead).
    double curvature = 0.0;
    int end = -1;  // an end contact's end point: 0 the segment's start, 1 its end
};

class PlanarOutline {
  public:
    // Throws InputError naming the polyline and segment of a zero-length segment (shorter than
    // 1e-12 of the outline's extent), a polyline of fewer than two points, a non-finite
    // coordinate or a disc of non-positive radius.
    PlanarOutline(std::vector<std::vector<Vec3>> polylines, std::vector<OutlineDisc> discs);

    std::size_t size() const { return segments_.size() + discs_.size(); }
    std::size_t segment_count() const { return segments_.size(); }
    bool is_segment(std::size_t feature) const { return feature < segments_.size(); }
    contact::Segment segment(std::size_t k) const {  // world coordinates
        return {segments_[k].p + offset_, segments_[k].q + offset_};
    }
    OutlineDisc disc(std::size_t feature) const {  // feature >= segment_count()
        const OutlineDisc& d = discs_[feature - segments_.size()];
        return {d.center + offset_, d.radius};
    }
    // A segment's length, a disc's circumference: per unit thickness, the area of the
    // feature (its share of a wall's area in contact, paper 000 eq 5 in the plane).
    double feature_length(std::size_t feature) const { return length_[feature]; }
    double total_length() const { return total_length_; }
    // Unit left normal of segment k (its face normal).
    Vec3 face_normal(std::size_t k) const { return normal_[k]; }

    void translate(const Vec3& displacement) {
        offset_ += Vec3{displacement.x, displacement.y, 0.0};
    }
    void place_at(const Vec3& offset) { offset_ = {offset.x, offset.y, 0.0}; }
    Vec3 offset() const { return offset_; }
    Vec3 bounds_lo() const { return bounds_lo_ + offset_; }
    Vec3 bounds_hi() const { return bounds_hi_ + offset_; }

    // Features whose distance from center is below reach, ascending (out is cleared).
    void candidate_features(const Vec3& center, double reach,
                            std::vector<std::uint32_t>& out) const;

    // The contacts of a disc (centre, radius) or of an ellipse with the candidate features
    // (out is cleared, ascending by feature), by the rules above.
    void resolve_disc(const Vec3& center, double radius, std::span<const std::uint32_t> features,
                      std::vector<OutlineContact>& out) const;
    void resolve_ellipse(const contact::Ellipse& ellipse, std::span<const std::uint32_t> features,
                         std::vector<OutlineContact>& out) const;

    // The contact of an ellipse with one feature, without the vertex rules (the start-frame
    // term finds a contact again one drift back; `normal_angle_guess`, a fixed disc's warm
    // start).
    std::optional<OutlineContact> ellipse_feature_contact(
        const contact::Ellipse& ellipse, std::uint32_t feature,
        std::optional<double> normal_angle_guess = {}) const;

  private:
    // The other segment's end at a segment's end point, if another segment ends there.
    struct Link {
        std::int64_t segment = -1;
        int end = 0;
    };
    void link_shared_ends(double tolerance);
    void drop_shared_vertex_duplicates(std::vector<OutlineContact>& out) const;

    std::vector<contact::Segment> segments_;  // in the outline's frame
    std::vector<Vec3> normal_;
    std::vector<std::array<Link, 2>> links_;  // per segment: at its start (0) and end (1)
    std::vector<OutlineDisc> discs_;
    std::vector<double> length_;
    double total_length_ = 0.0;
    Vec3 offset_;
    Vec3 bounds_lo_, bounds_hi_;
    mutable std::vector<char> drop_;  // scratch of the vertex rules (the force loop is serial)
};

}  // namespace grainlab::boundary
