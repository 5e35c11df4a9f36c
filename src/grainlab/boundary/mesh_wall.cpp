#include "grainlab/boundary/mesh_wall.hpp"

#include <utility>

namespace grainlab::boundary {

MeshWall::MeshWall(std::string wall_name, TriangleMesh mesh, contact::MaterialIndex wall_material,
                   Vec3 wall_velocity, WallServo wall_servo, Vec3 compression_axis)
    : name(std::move(wall_name)),
      velocity(wall_velocity),
      material(wall_material),
      servo(wall_servo),
      servo_axis(compression_axis),
      mesh_(std::move(mesh)) {
    // Flat and axis-aligned: no thickness along the axis (to the mesh's coincidence
    // tolerance) and every facet facing the same way along it.
    const Vec3 extent = mesh_.bounds_hi() - mesh_.bounds_lo();
    for (int a = 0; a < 3 && !flat_axis_; ++a) {
        if (extent[a] > mesh_.coincidence_tolerance()) continue;
        const int sign = mesh_.facet_normal(0)[a] > 0.0 ? 1 : -1;
        bool same = true;
        for (std::size_t k = 0; k < mesh_.size() && same; ++k)
            same = mesh_.facet_normal(k)[a] * sign > 0.0;
        if (same) {
            flat_axis_ = a;
            flat_sign_ = sign;
        }
    }
    if (servo_axis == Vec3{} && flat_axis_) servo_axis[*flat_axis_] = flat_sign_;
}

std::optional<AlignedFace> MeshWall::aligned_face() const {
    if (!flat_axis_) return std::nullopt;
    const int a = *flat_axis_;
    return AlignedFace{a, flat_sign_, 0.5 * (mesh_.bounds_lo()[a] + mesh_.bounds_hi()[a])};
}

void MeshWall::contacts(const Vec3& x, double radius, std::span<const std::uint32_t> facets,
                        std::vector<FeatureContact>& out) const {
    mesh_.resolve_contacts(x, radius, facets, resolved_);
    out.clear();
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

}  // namespace grainlab::boundary
