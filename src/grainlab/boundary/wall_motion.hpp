#pragma once
// What every wall shares: how it moves (generalised velocities: a rigid translation and,
// for a cylinder, a radial rate), the generalised force the particles' contacts exert
// conjugate to that motion (so its work is force . displacement summed over the
// coordinates), the contact point a shape reports, the interface of shapes that touch a
// sphere at several points (meshes), and the stress servo.
#include <algorithm>
#include <concepts>
#include <cstdint>
#include <span>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

struct WallMotion {
    Vec3 velocity;               // m/s, rigid translation
    double radial_velocity = 0;  // m/s, rate of the radius (cylinders)
};

// Sum over a wall's contacts of the force the wall exerts on the particles, projected on the
// wall's coordinates: the translation part and the radial part (F . e_r at each contact).
struct GeneralizedForce {
    Vec3 force;
    double radial = 0.0;

    GeneralizedForce& operator+=(const GeneralizedForce& o) {
        force += o.force;
        radial += o.radial;
        return *this;
    }
    // Work over a step with the mean of two generalised forces (midpoint rule).
    static double work(const GeneralizedForce& a, const GeneralizedForce& b, const Vec3& shift,
                       double radial_shift) {
        return 0.5 * (dot(a.force + b.force, shift) + (a.radial + b.radial) * radial_shift);
    }
};

// Geometry of one particle-wall contact, from the particle's side.
struct WallContactPoint {
    Vec3 normal;            // unit, from the particle centre towards the wall
    double overlap = 0.0;   // > 0 in contact
    Vec3 surface_velocity;  // velocity of the wall surface at the contact
    Vec3 radial;            // unit radial direction (cylinders), zero otherwise
    // How the normal turns as the particle's centre moves by dx relative to the surface:
    // dn = curvature (dx - n (n . dx) - axis (axis . dx)) (contact/start_frame.hpp); 0 for
    // a plane or a facet, -1/rho about a cylinder's axis for a sphere inside it.
    double curvature = 0.0;  // 1/m
    Vec3 curvature_axis;     // unit, the direction of motion that does not turn the normal
    // A 2D ellipse: the lever from its centre to the contact point, off the normal
    // (engine/wall_set.hpp); otherwise (r - overlap / 2) along the normal.
    bool offset = false;
    Vec3 lever{};
};

// A contact of a shape made of features (the facets of a mesh): the feature that owns it
// and its geometry.
struct FeatureContact {
    std::uint32_t feature = 0;
    WallContactPoint point;
};

// A shape that a sphere may touch at several points. Instead of gap() and contact() it lists
// the features within reach of a sphere (ascending; the candidates, one per feature) and
// resolves the contacts of a sphere with a set of candidate features (each physical contact
// once, owned by one of them, ascending by feature); feature_area() gives the area a
// touched feature adds to the wall's area in contact (paper 000 eq 5).
template <class Wall>
concept MultiContactWall = requires(const Wall& wall, const Vec3& x, double r,
                                    std::vector<std::uint32_t>& near,
                                    std::span<const std::uint32_t> features,
                                    std::vector<FeatureContact>& out) {
    wall.features_near(x, r, near);
    wall.contacts(x, r, features, out);
    { wall.feature_area(std::uint32_t{}) } -> std::convertible_to<double>;
};

// Stress servo of a wall (PFC style, paper 000): the wall moves at
//   speed = relaxation (F_target - F_measured) / (K dt),  |speed| <= max_speed,
// along its compression direction, K the summed normal stiffness of its contacts, and
// F_target = target_stress x area (the area in contact, or the whole wall face).
struct WallServo {
    bool active = false;
    double target_stress = 0.0;  // Pa, compression positive
    double relaxation = 0.2;     // 0 < relaxation <= 1
    double max_speed = 1e-3;     // m/s (paper 000 caps the loading wall at 1 mm/s)
    // max_speed = "auto": the stage sets max_speed from an inertia number before it runs
    // (lab/automatic_speeds.hpp); a resolved speed is saved with the state, the flag need not.
    bool automatic_speed = false;
    bool whole_wall_area = false;
    // For a flat axis-aligned mesh (a box face): the face of the sample box the wall closes,
    // as for plane walls, rather than its facets' area (a coarse face overhangs the sample).
    bool sample_face_area = false;

    // Compression speed (positive: towards the sample), from the contacts' summed normal
    // stiffness k and their acting dashpots' c (docs/theory/boundaries.md, "Servo walls"):
    // moving at v over a step changes the force by k v dt + c (v - v_last), so
    //     v = (beta (F_target - F) + c v_last) / (k dt + c)
    // takes the share beta of the error away each step, with or without dashpots (without
    // them, v = beta (F_target - F) / (k dt)).
    double speed(double measured_force, double target_force, double stiffness, double time_step,
                 double damping = 0.0, double last_speed = 0.0) const {
        if (!(stiffness > 0.0)) return measured_force < target_force ? max_speed : 0.0;
        const double s = (relaxation * (target_force - measured_force) + damping * last_speed) /
                         (stiffness * time_step + damping);
        return std::clamp(s, -max_speed, max_speed);
    }
};

}  // namespace grainlab::boundary
