#pragma once
// The sample's extent as its boundaries define it: per axis the periodic length, or the gap
// between two opposing axis-aligned walls (plane walls, or flat mesh walls such as built-in
// box faces), or the diameter of a cylinder wall (x, y).
// Gives the volume (for stress and void ratio), the areas servos load, and the strains.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "grainlab/boundary/cylinder_wall.hpp"
#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/boundary/plane_wall.hpp"

namespace grainlab::engine {

struct SampleGeometry {
    std::array<std::optional<double>, 3> extent;  // m
    std::optional<double> cylinder_radius;

    std::optional<double> volume() const {
        if (cylinder_radius && extent[2])
            return std::numbers::pi * *cylinder_radius * *cylinder_radius * *extent[2];
        if (extent[0] && extent[1] && extent[2]) return *extent[0] * *extent[1] * *extent[2];
        return std::nullopt;
    }
    // Area of the face normal to `axis`.
    std::optional<double> face_area(int axis) const {
        if (cylinder_radius && axis == 2)
            return std::numbers::pi * *cylinder_radius * *cylinder_radius;
        const auto& a = extent[(axis + 1) % 3];
        const auto& b = extent[(axis + 2) % 3];
        if (a && b) return *a * *b;
        return std::nullopt;
    }
};

inline std::optional<int> aligned_axis(const Vec3& normal, int& sign) {
    for (int a = 0; a < 3; ++a)
        if (std::abs(std::abs(normal[a]) - 1.0) < 1e-12) {
            sign = normal[a] > 0 ? 1 : -1;
            return a;
        }
    return std::nullopt;
}

inline SampleGeometry sample_geometry(const std::optional<boundary::PeriodicBox>& box,
                                      const std::vector<boundary::PlaneWall>& planes,
                                      const std::vector<boundary::CylinderWall>& cylinders,
                                      const std::vector<boundary::MeshWall>& meshes = {}) {
    SampleGeometry g;
    for (int a = 0; a < 3; ++a) {
        if (box && box->periodic[a]) {
            g.extent[a] = box->length[a];
            continue;
        }
        std::optional<double> lower, upper;
        for (const auto& w : planes) {
            int sign = 0;
            if (aligned_axis(w.normal, sign) != a) continue;
            if (sign > 0) lower = w.point[a];
            else upper = w.point[a];
        }
        for (const auto& m : meshes) {
            const auto face = m.aligned_face();
            if (!face || face->axis != a) continue;
            if (face->sign > 0) lower = face->position;
            else upper = face->position;
        }
        if (lower && upper) g.extent[a] = *upper - *lower;
    }
    if (!cylinders.empty()) {
        g.cylinder_radius = cylinders.front().radius;
        g.extent[0] = g.extent[1] = 2.0 * cylinders.front().radius;
    }
    return g;
}

}  // namespace grainlab::engine
