#include "grainlab/boundary/mesh_wall.hpp"

#include <utility>

namespace grainlab::boundary {

MeshWall::MeshWall(std::string wall_name, Shape shape, contact::MaterialIndex wall_material,
                   Vec3 wall_velocity, WallServo wall_servo, Vec3 compression_axis)
    : name(std::move(wall_name)),
      velocity(wall_velocity),
      material(wall_material),
      servo(wall_servo),
      servo_axis(compression_axis),
      shape_(std::move(shape)) {
    // Flat and axis-aligned: no thickness along the axis (to the mesh's coincidence tolerance,
    // or 1e-12 of an outline's extent) and every facet or segment facing the same way along it.
    const auto find_axis = [&](const Vec3& extent, double tolerance, int axes, std::size_t count,
                               const auto& normal) {
        for (int a = 0; a < axes && !flat_axis_; ++a) {
            if (extent[a] > tolerance) continue;
            const int sign = normal(0)[a] > 0.0 ? 1 : -1;
            bool same = true;
            for (std::size_t k = 0; k < count && same; ++k) same = normal(k)[a] * sign > 0.0;
            if (same) {
                flat_axis_ = a;
                flat_sign_ = sign;
            }
        }
    };
    if (const TriangleMesh* mesh = std::get_if<TriangleMesh>(&shape_)) {
        find_axis(mesh->bounds_hi() - mesh->bounds_lo(), mesh->coincidence_tolerance(), 3,
                  mesh->size(), [&](std::size_t k) { return mesh->facet_normal(k); });
    } else if (const PlanarOutline& o = std::get<PlanarOutline>(shape_);
               o.segment_count() == o.size()) {
        const Vec3 extent = o.bounds_hi() - o.bounds_lo();
        find_axis(extent, 1e-12 * norm(extent), 2, o.size(),
                  [&](std::size_t k) { return o.face_normal(k); });
    }
    if (servo_axis == Vec3{} && flat_axis_) servo_axis[*flat_axis_] = flat_sign_;
}

std::size_t MeshWall::feature_count() const {
    return std::visit([](const auto& shape) { return shape.size(); }, shape_);
}

double MeshWall::total_area() const {
    if (const PlanarOutline* o = outline()) return o->total_length();
    return std::get<TriangleMesh>(shape_).total_area();
}

double MeshWall::feature_area(std::uint32_t feature) const {
    if (const PlanarOutline* o = outline()) return o->feature_length(feature);
    return std::get<TriangleMesh>(shape_).facet_area(feature);
}

Vec3 MeshWall::reference_point() const {
    return std::visit([](const auto& shape) { return shape.offset(); }, shape_);
}

void MeshWall::place_at(const Vec3& offset) {
    std::visit([&](auto& shape) { shape.place_at(offset); }, shape_);
}

void MeshWall::translate(const Vec3& displacement) {
    std::visit([&](auto& shape) { shape.translate(displacement); }, shape_);
}

std::optional<AlignedFace> MeshWall::aligned_face() const {
    if (!flat_axis_ || removed) return std::nullopt;  // a removed wall bounds nothing
    const int a = *flat_axis_;
    const auto [lo, hi] = std::visit(
        [](const auto& shape) {
            return std::pair{shape.bounds_lo(), shape.bounds_hi()};
        },
        shape_);
    return AlignedFace{a, flat_sign_, 0.5 * (lo[a] + hi[a])};
}

void MeshWall::features_near(const Vec3& x, double reach, std::vector<std::uint32_t>& out) const {
    if (removed) {
        out.clear();
        return;
    }
    if (const PlanarOutline* o = outline())
        o->candidate_features(x, reach, out);
    else
        std::get<TriangleMesh>(shape_).candidate_facets(x, reach, out);
}

WallContactPoint MeshWall::outline_point(const OutlineContact& c, const Vec3& centre,
                                         bool ellipse) const {
    // A face's normal does not turn as the particle slides along it; an end point's or a
    // disc's turns about the z axis.
    WallContactPoint point{c.normal, c.overlap, velocity, {}, c.curvature, {}};
    if (c.curvature != 0.0) point.curvature_axis = {0.0, 0.0, 1.0};
    if (ellipse) {
        point.offset = true;
        point.lever = c.point - Vec3{centre.x, centre.y, 0.0};
    }
    return point;
}

void MeshWall::contacts(const Vec3& x, double radius, std::span<const std::uint32_t> features,
                        std::vector<FeatureContact>& out) const {
    out.clear();
    if (removed) return;
    if (const PlanarOutline* o = outline()) {
        o->resolve_disc(x, radius, features, outline_resolved_);
        for (const OutlineContact& c : outline_resolved_)
            out.push_back({c.feature, outline_point(c, x, false)});
        return;
    }
    std::get<TriangleMesh>(shape_).resolve_contacts(x, radius, features, resolved_);
    for (const MeshContact& c : resolved_) {
        // A face's normal does not turn as the sphere slides over it; an edge's or a vertex's
        // points from the centre to the feature, as a pair's (contact/start_frame.hpp), and
        // an edge's does not turn with motion along the edge.
        const double distance = radius - c.overlap;
        const double curvature =
            c.feature == MeshContact::Feature::face || !(distance > 0.0) ? 0.0 : 1.0 / distance;
        out.push_back({c.facet, {c.normal, c.overlap, velocity, {}, curvature, c.edge_direction}});
    }
}

void MeshWall::ellipse_contacts(const contact::Ellipse& ellipse,
                                std::span<const std::uint32_t> features,
                                std::vector<FeatureContact>& out) const {
    out.clear();
    const PlanarOutline* o = outline();
    if (removed || !o) return;
    o->resolve_ellipse(ellipse, features, outline_resolved_);
    for (const OutlineContact& c : outline_resolved_)
        out.push_back({c.feature, outline_point(c, ellipse.center, true)});
}

}  // namespace grainlab::boundary
