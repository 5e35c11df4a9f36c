#pragma once
// The inner surface of a vertical circular cylinder (axis along z): the radial confining
// wall of a triaxial cell (paper 001). Particles are inside; the radius can change at a
// prescribed rate or under a stress servo. Flat platens are plane walls.
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

struct CylinderWall {
    CylinderWall() = default;
    CylinderWall(std::string name_, const Vec3& axis_point_, double radius_,
                 double radial_velocity_ = 0.0, contact::MaterialIndex material_ = 0,
                 const WallServo& servo_ = {})
        : name(std::move(name_)),
          axis_point(axis_point_),
          radius(radius_),
          radial_velocity(radial_velocity_),
          material(material_),
          servo(servo_) {}

    std::string name;
    Vec3 axis_point;             // a point of the axis (its z is irrelevant)
    double radius = 0.0;         // m
    double radial_velocity = 0;  // m/s, dR/dt
    contact::MaterialIndex material = 0;
    WallServo servo;

    double radial_distance(const Vec3& x) const {
        return std::hypot(x.x - axis_point.x, x.y - axis_point.y);
    }
    double gap(const Vec3& x, double r) const { return radius - radial_distance(x) - r; }

    std::optional<WallContactPoint> contact(const Vec3& x, double r) const {
        const double rho = radial_distance(x);
        const double overlap = rho + r - radius;
        if (overlap <= 0.0 || rho == 0.0) return std::nullopt;
        const Vec3 radial{(x.x - axis_point.x) / rho, (x.y - axis_point.y) / rho, 0.0};
        // The normal is the radial direction through the centre: it turns with the centre's
        // motion around the axis, -1/rho per metre, not with its motion along the axis.
        return WallContactPoint{radial, overlap, radial * radial_velocity, radial, -1.0 / rho,
                                {0.0, 0.0, 1.0}};
    }

    WallMotion motion() const { return {{}, radial_velocity}; }
    void move(const WallMotion& displacement) { radius += displacement.radial_velocity; }
    Vec3 reference_point() const { return {radius, 0.0, 0.0}; }

    // Servo: compression shrinks the radius; the wall pushes inwards (F . e_r < 0).
    double compression_force(const GeneralizedForce& f) const { return -f.radial; }
    void set_compression_speed(double speed) { radial_velocity = -speed; }
    double compression_speed() const { return -radial_velocity; }

    double area(double height) const { return 2.0 * std::numbers::pi * radius * height; }
};

}  // namespace grainlab::boundary
