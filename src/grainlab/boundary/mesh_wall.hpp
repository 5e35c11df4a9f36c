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
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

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
    MeshWall(std::string name, TriangleMesh mesh, contact::MaterialIndex material,
             Vec3 velocity = {}, WallServo servo = {}, Vec3 servo_axis = {});

    std::string name;
    Vec3 velocity;  // prescribed translation velocity (m/s)
    contact::MaterialIndex material = 0;
    WallServo servo;
    Vec3 servo_axis;

    const TriangleMesh& mesh() const { return mesh_; }
    double total_area() const { return mesh_.total_area(); }  // paper 000 eq 5
    // Box-face geometry (for the sample's extent), when the mesh is one.
    std::optional<AlignedFace> aligned_face() const;

    // The MultiContactWall interface (wall_motion.hpp); features are facet indices.
    void features_near(const Vec3& x, double reach, std::vector<std::uint32_t>& out) const {
        mesh_.candidate_facets(x, reach, out);
    }
    void contacts(const Vec3& x, double radius, std::span<const std::uint32_t> facets,
                  std::vector<FeatureContact>& out) const;
    double feature_area(std::uint32_t facet) const { return mesh_.facet_area(facet); }

    WallMotion motion() const { return {velocity, 0.0}; }
    void move(const WallMotion& displacement) { mesh_.translate(displacement.velocity); }
    Vec3 reference_point() const { return mesh_.offset(); }
    void place_at(const Vec3& offset) { mesh_.place_at(offset); }  // e.g. from a saved state

    // Servo: the measured force is the component along servo_axis of the force the wall
    // exerts on the particles (positive in compression).
    double compression_force(const GeneralizedForce& f) const { return dot(f.force, servo_axis); }
    void set_compression_speed(double speed) { velocity = servo_axis * speed; }

  private:
    TriangleMesh mesh_;
    std::optional<int> flat_axis_;  // axis of an aligned face (its sign in flat_sign_)
    int flat_sign_ = 1;
    // Scratch for resolve_contacts(), kept to avoid an allocation per sphere (the force
    // loop is serial).
    mutable std::vector<MeshContact> resolved_;
};

}  // namespace grainlab::boundary
