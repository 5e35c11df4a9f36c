#pragma once
// A rigid wall made of a triangle mesh (boundary/triangle_mesh.hpp), imported from STL or
// built in (box faces), translating as one body at a prescribed velocity or under a stress
// servo along a given direction. A sphere may touch it at several points (a sphere in a
// corner of a box touches two or three faces), so it is a MultiContactWall: the force loop
// lists one candidate per nearby facet and asks resolve_contacts() for the contacts, each
// physical contact once even on a shared edge or vertex of a flat surface.
//
// Area (paper 000): the mesh's area is the sum of its facets' areas (eq 5); the area in
// contact is the sum of the areas of the facets that carry a contact, measured by the force
// loop (WallSet::contact_area). The servo's target force is the target stress times the
// area in contact, or times the whole area with servo.whole_wall_area.
//
// In 2D the wall is a planar outline of segments and fixed discs (planar_outline.hpp) and its
// areas are lengths (per unit thickness). A wall may be removed at the start of a stage (the
// hopper's plug, paper 003): it then touches nothing.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "grainlab/boundary/planar_outline.hpp"
#include "grainlab/boundary/triangle_mesh.hpp"
#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

// A mesh whose facets all lie in one plane normal to a coordinate axis, facing one way
// (a box face): it bounds the sample along that axis like an axis-aligned plane wall.
struct AlignedFace {
    int axis = 0;
    int sign = 1;           // +1: facets face +axis (the wall is the sample's lower bound)
    double position = 0.0;  // m, coordinate of the plane along the axis
};

class MeshWall {
  public:
    // servo_axis: unit direction in which the servo pushes the wall (towards the sample);
    // left zero it is the facets' normal of an aligned face and must be given otherwise.
    // A triangle mesh (3D) or an outline of the plane (2D).
    using Shape = std::variant<TriangleMesh, PlanarOutline>;
    MeshWall(std::string name, Shape shape, contact::MaterialIndex material, Vec3 velocity = {},
             WallServo servo = {}, Vec3 servo_axis = {});

    std::string name;
    Vec3 velocity;  // prescribed translation velocity (m/s)
    contact::MaterialIndex material = 0;
    WallServo servo;
    Vec3 servo_axis;
    // Absent: taken away (Simulation::remove_mesh_wall) or not yet put in (add_mesh_wall); it
    // then touches nothing and bounds nothing.
    bool removed = false;

    // The 3D triangle mesh (std::bad_variant_access for an outline).
    const TriangleMesh& mesh() const { return std::get<TriangleMesh>(shape_); }
    // The 2D outline, or null for a triangle mesh.
    const PlanarOutline* outline() const { return std::get_if<PlanarOutline>(&shape_); }
    std::size_t feature_count() const;
    double total_area() const;  // paper 000 eq 5; in 2D the outline's length
    // Box-face geometry (for the sample's extent), when the mesh is one.
    std::optional<AlignedFace> aligned_face() const;

    // The MultiContactWall interface (wall_motion.hpp); features are facet indices, or an
    // outline's features.
    void features_near(const Vec3& x, double reach, std::vector<std::uint32_t>& out) const;
    void contacts(const Vec3& x, double radius, std::span<const std::uint32_t> features,
                  std::vector<FeatureContact>& out) const;
    // An ellipse's contacts with an outline (2D), the lever to each contact point set.
    void ellipse_contacts(const contact::Ellipse& ellipse, std::span<const std::uint32_t> features,
                          std::vector<FeatureContact>& out) const;
    double feature_area(std::uint32_t feature) const;

    WallMotion motion() const { return {velocity, 0.0}; }
    void move(const WallMotion& displacement) { translate(displacement.velocity); }
    Vec3 reference_point() const;
    void place_at(const Vec3& offset);  // e.g. from a saved state

    // Servo: the measured force is the component along servo_axis of the force the wall
    // exerts on the particles (positive in compression).
    double compression_force(const GeneralizedForce& f) const { return dot(f.force, servo_axis); }
    void set_compression_speed(double speed) { velocity = servo_axis * speed; }
    double compression_speed() const { return dot(velocity, servo_axis); }

  private:
    void translate(const Vec3& displacement);
    WallContactPoint outline_point(const OutlineContact& c, const Vec3& centre, bool ellipse) const;

    Shape shape_;
    std::optional<int> flat_axis_;  // axis of an aligned face (its sign in flat_sign_)
    int flat_sign_ = 1;
    // Scratch for resolve_contacts(), kept to avoid an allocation per sphere (the force
    // loop is serial).
    mutable std::vector<MeshContact> resolved_;
    mutable std::vector<OutlineContact> outline_resolved_;
};

}  // namespace grainlab::boundary
