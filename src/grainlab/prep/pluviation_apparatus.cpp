#include "grainlab/prep/pluviation_apparatus.hpp"

#include <cmath>

namespace grainlab::prep {

double PluviationApparatus::funnel_top() const {
    return drop_height + 0.5 * (hopper_width - opening) * std::tan(funnel_angle);
}

std::pair<Vec3, Vec3> PluviationApparatus::fill_region() const {
    const double half = 0.5 * hopper_width, top = funnel_top();
    return {{axis() - half, top, -1.0}, {axis() + half, top + hopper_height, 1.0}};
}

std::vector<Vec3> sieve_wire_centres(const PluviationApparatus& a) {
    std::vector<Vec3> centres;
    if (!a.sieves) return centres;
    const DiffuserSieves& s = *a.sieves;
    const double r = 0.5 * s.wire_diameter;
    for (std::size_t layer = 0; layer < s.heights.size(); ++layer) {
        // Layer 0 has a wire on the mold's axis; each next one is shifted by half a spacing.
        const double shift = 0.5 * s.spacing * static_cast<double>(layer % 2);
        const double reach = 0.5 * s.width - r;
        const auto count = static_cast<long>(std::floor((reach + shift) / s.spacing));
        for (long k = -count; k <= count; ++k) {
            const double x = a.axis() + shift + static_cast<double>(k) * s.spacing;
            if (std::abs(x - a.axis()) <= reach) centres.push_back({x, s.heights[layer], 0.0});
        }
    }
    return centres;
}

std::vector<boundary::MeshWall> pluviation_walls(const PluviationApparatus& a) {
    using Polyline = std::vector<Vec3>;
    const double w = a.mold_width, h = a.mold_height;
    const double x0 = a.axis(), half = 0.5 * a.hopper_width, mouth = 0.5 * a.opening;
    const double y_open = a.drop_height, y_funnel = a.funnel_top();
    const double y_top = y_funnel + a.hopper_height;
    std::vector<boundary::MeshWall> walls;
    // Left of each segment's direction is its inside: along the floor, down the left wall, up
    // the right one; each a flat wall facing the mold, as a box's faces are.
    // Their stress is over the sample's face, as the thesis's sigma_h = (F_left + F_right) / 2h
    // (its eq 5.3), h the sample's height, once a plate closes the sample; a servo is off.
    boundary::WallServo sample_face;
    sample_face.sample_face_area = true;
    const auto wall = [&](const char* name, Vec3 from, Vec3 to) {
        walls.emplace_back(name, boundary::PlanarOutline({Polyline{from, to}}, {}), a.material,
                           Vec3{}, sample_face);
    };
    wall("mold_floor", {0, 0, 0}, {w, 0, 0});
    wall("mold_left", {0, h, 0}, {0, 0, 0});
    wall("mold_right", {w, 0, 0}, {w, h, 0});
    walls.emplace_back(
        "hopper",
        boundary::PlanarOutline(
            {Polyline{{x0 - half, y_top, 0}, {x0 - half, y_funnel, 0}, {x0 - mouth, y_open, 0}},
             Polyline{{x0 + mouth, y_open, 0}, {x0 + half, y_funnel, 0}, {x0 + half, y_top, 0}}},
            {}),
        a.material);
    walls.emplace_back(
        "plug",
        boundary::PlanarOutline({Polyline{{x0 - mouth, y_open, 0}, {x0 + mouth, y_open, 0}}}, {}),
        a.material);
    if (a.sieves) {
        std::vector<boundary::OutlineDisc> wires;
        for (const Vec3& c : sieve_wire_centres(a))
            wires.push_back({c, 0.5 * a.sieves->wire_diameter});
        walls.emplace_back("sieves", boundary::PlanarOutline({}, std::move(wires)), a.material);
    }
    return walls;
}

}  // namespace grainlab::prep
