#pragma once
// An infinite rigid plane that particles touch on the side its normal points to. It is a
// contact partner of infinite mass and uses the run's contact law with its own material
// (so its friction and stiffness may differ from the particles'). It moves at a prescribed
// velocity or, with a servo, along its normal to hold a target stress; the work it does is
// booked in W_boundary.
#include <optional>
#include <string>
#include <utility>

#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

struct PlaneWall {
    PlaneWall() = default;
    PlaneWall(std::string name_, const Vec3& point_, const Vec3& normal_, const Vec3& velocity_ = {},
              contact::MaterialIndex material_ = 0, const WallServo& servo_ = {})
        : name(std::move(name_)),
          point(point_),
          normal(normal_),
          velocity(velocity_),
          material(material_),
          servo(servo_) {}

    std::string name;
    Vec3 point;                      // a point of the plane
    Vec3 normal;                     // unit normal, pointing towards the particles
    Vec3 velocity;                   // prescribed translation velocity (m/s)
    contact::MaterialIndex material = 0;
    WallServo servo;

    // Signed distance of a point from the plane (positive on the particles' side).
    double distance(const Vec3& x) const { return dot(x - point, normal); }

    // Gap between a sphere's surface and the wall, for candidate selection.
    double gap(const Vec3& x, double radius) const { return distance(x) - radius; }

    std::optional<WallContactPoint> contact(const Vec3& x, double radius) const {
        const double d = distance(x);
        if (d >= radius) return std::nullopt;
        return WallContactPoint{-normal, radius - d, velocity, {}, 0.0, {}};  // does not turn
    }

    WallMotion motion() const { return {velocity, 0.0}; }
    void move(const WallMotion& displacement) { point += displacement.velocity; }
    Vec3 reference_point() const { return point; }

    // Servo: compression is along the normal; the measured force is the normal component of
    // the force the wall exerts on the particles.
    double compression_force(const GeneralizedForce& f) const { return dot(f.force, normal); }
    void set_compression_speed(double speed) { velocity = normal * speed; }
    double compression_speed() const { return dot(velocity, normal); }
};

}  // namespace grainlab::boundary
