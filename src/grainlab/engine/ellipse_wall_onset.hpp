#pragma once
// An ellipse's wall contact for the onset forces (contact_onset.hpp; docs/theory/
// two-dimensions.md, "Ellipses"): whether it may have started at this step or end within the
// next two, and the shape its overlap is found again from a drift back and ahead.
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/engine/contact_onset.hpp"

namespace grainlab::engine {

// At the contact point's present rate relative to the surface, `v_rel`.
inline bool ellipse_wall_onset_candidate(const boundary::WallContactPoint& point,
                                         const Vec3& v_rel, double time_step) {
    const double closing = dot(point.normal, v_rel) * 2.0 * time_step;
    return point.overlap - closing <= 0.0 || point.overlap + closing < 0.0;
}

// A plane's or a segment's face (the normal stays), a segment's end or a fixed disc (found
// again near the normal).
template <class Wall>
EllipseOnset ellipse_wall_onset(const Wall& wall, std::uint32_t feature,
                                const boundary::WallContactPoint& point) {
    const Vec3& n = point.normal;
    EllipseOnset e{EllipseOnset::Kind::face, point.lever, {}, std::atan2(n.y, n.x), {}, 0.0};
    if constexpr (std::is_same_v<Wall, boundary::PlaneWall>) {
        e.feature = wall.point;
    } else if constexpr (std::is_same_v<Wall, boundary::MeshWall>) {
        const boundary::PlanarOutline& outline = *wall.outline();
        if (!outline.is_segment(feature)) {
            const boundary::OutlineDisc d = outline.disc(feature);
            e.kind = EllipseOnset::Kind::point;
            e.feature = d.center;
            e.feature_radius = d.radius;
        } else {
            const contact::Segment s = outline.segment(feature);
            e.feature = s.p;
            // An end unless both ends lie equally deep along the normal, by the test of
            // contact::ellipse_segment_contact; then the one deeper along it.
            if (std::abs(dot(s.p - s.q, n)) > 0.5e-12 * norm(s.q - s.p)) {
                e.kind = EllipseOnset::Kind::point;
                e.feature = dot(s.p, n) < dot(s.q, n) ? s.p : s.q;
            }
        }
    }
    return e;
}

}  // namespace grainlab::engine
