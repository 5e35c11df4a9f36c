#pragma once
// A rigid wall made of triangles (facets), imported from STL or built in (box faces), that
// moves as one body. It answers the two geometric questions the force loop asks of it: which
// facets are near a sphere, and which contacts the sphere has with the mesh, each physical
// contact reported once even where the sphere touches several facets at a shared edge or
// vertex.
//
// Orientation: the normal of facet (a, b, c) is (b - a) x (c - a) normalised (right-hand
// rule, as in STL), and particles are expected on the side it points to. The built-in box
// faces point into the box. Contact detection itself is two-sided (a sphere behind a facet
// still touches it); a caller may compare a contact normal with facet_normal() to find
// particles that got behind a one-sided wall.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "grainlab/core/vec3.hpp"

namespace grainlab::boundary {

struct Triangle {
    Vec3 a, b, c;
};

// Twice the area is |(b - a) x (c - a)|.
double triangle_area(const Triangle& t);
// A facet of zero area (collinear or coincident corners, to 1e-12 of its longest edge
// squared): it has no normal and cannot carry a contact.
bool is_degenerate(const Triangle& t);

// The feature of a triangle a closest point lies on. Index: for a vertex 0, 1, 2 = a, b, c;
// for an edge 0, 1, 2 = ab, bc, ca; 0 for the face interior.
struct ClosestPoint {
    enum class Feature { face, edge, vertex };
    Vec3 point;
    Feature feature = Feature::face;
    int index = 0;
};

// Closest point of triangle t to p, by Voronoi regions (Ericson, Real-Time Collision
// Detection, 2005, section 5.1.5).
ClosestPoint closest_point_on_triangle(const Vec3& p, const Triangle& t);

struct MeshContact {
    using Feature = ClosestPoint::Feature;
    std::uint32_t facet = 0;  // the facet that owns the contact (see resolve_contacts)
    Vec3 point;               // contact point on the mesh, in world coordinates
    Vec3 normal;              // unit vector from the sphere centre to the contact point
    double overlap = 0.0;     // radius - distance, > 0
    Feature feature = Feature::face;
    Vec3 edge_direction;      // unit, along the edge of an edge contact; zero otherwise
};

class TriangleMesh {
  public:
    enum class Side { low, high };

    // Vertices closer than weld_tolerance_relative x (bounding-box diagonal) are one vertex
    // of the adjacency. Throws InputError on an empty list, a non-finite coordinate or a
    // degenerate facet (with its index).
    explicit TriangleMesh(std::vector<Triangle> facets, double weld_tolerance_relative = 1e-9);

    // Built-in shapes. rectangle: two triangles, corner -> corner + u -> corner + u + v and
    // corner -> corner + u + v -> corner + v, normal along u x v. box_face: the face of the
    // box [lo, hi] at lo[axis] (Side::low) or hi[axis] (Side::high), normal into the box.
    // box_faces: all six faces (12 triangles), normals into the box.
    static std::vector<Triangle> rectangle(Vec3 corner, Vec3 edge_u, Vec3 edge_v);
    static std::vector<Triangle> box_face(Vec3 lo, Vec3 hi, int axis, Side side);
    static std::vector<Triangle> box_faces(Vec3 lo, Vec3 hi);

    std::size_t size() const { return local_.size(); }
    Triangle facet(std::size_t k) const;  // world coordinates
    Vec3 facet_normal(std::size_t k) const { return normal_[k]; }
    double facet_area(std::size_t k) const { return area_[k]; }
    // The contact area of a mesh is the sum of its facets' areas (paper 000 eq 5).
    double total_area() const { return total_area_; }

    // Rigid motion: the mesh stores its vertices in its own frame and an offset, so a
    // translation is O(1) and the search grid is never rebuilt.
    void translate(const Vec3& displacement) { offset_ += displacement; }
    void place_at(const Vec3& offset) { offset_ = offset; }  // e.g. from a saved state
    Vec3 offset() const { return offset_; }
    Vec3 bounds_lo() const { return bounds_lo_ + offset_; }
    Vec3 bounds_hi() const { return bounds_hi_ + offset_; }

    // Adjacency from welded vertex positions: vertex_index(k, corner) is the welded vertex
    // of corner 0, 1, 2 (a, b, c) of facet k; facets_at_vertex lists, ascending, the facets
    // that share vertex v; facets_on_edge the facets (k included) sharing edge e of facet k
    // (0 = ab, 1 = bc, 2 = ca).
    std::size_t vertex_count() const { return vertex_start_.size() - 1; }
    std::uint32_t vertex_index(std::size_t k, int corner) const {
        return corner_vertex_[k][corner];
    }
    std::span<const std::uint32_t> facets_at_vertex(std::uint32_t v) const;
    std::vector<std::uint32_t> facets_on_edge(std::size_t k, int edge) const;
    double weld_tolerance() const { return weld_tolerance_; }
    // Two contact points closer than this are the same point: the weld tolerance, but no less
    // than 1e-12 of the coordinates' scale, so round-off never splits a shared edge point.
    double coincidence_tolerance() const { return coincidence_tolerance_; }

    // Facets whose closest point is within reach of center, ascending (out is cleared).
    // A uniform grid over the facets' bounding boxes keeps this cheap for large meshes.
    void candidate_facets(Vec3 center, double reach, std::vector<std::uint32_t>& out) const;

    // The contacts of a sphere with the mesh (out is cleared, sorted by facet). facets must
    // hold every facet within radius of the centre (candidate_facets(center, radius, ...)).
    // One contact per local minimum of the distance to the mesh surface:
    //  - a face-interior closest point is a contact of its facet;
    //  - an edge or vertex closest point P of facet k is shared with every facet that
    //    contains P: if one of them has its own closest point elsewhere (so closer), P is
    //    not a minimum and is dropped (a sphere beside a convex ridge touches the face, not
    //    the edge); otherwise the contact is reported once, owned by the lowest facet index
    //    among those whose closest point is P (its point, normal and overlap taken from the
    //    sharer whose closest point lies on the largest feature, face before edge before
    //    vertex, since the sharers agree only to the coincidence tolerance);
    //  - finally, contacts at coincident points (within coincidence_tolerance) merge into one that
    //    keeps the lowest facet index and the same choice of geometry (duplicated facets,
    //    meshes whose edges do not share both vertices).
    // So a sphere on the shared edge or vertex of a flat surface gets one contact, while a
    // sphere in a concave corner keeps one contact per face it touches. The overlap is exact
    // to round-off; the point too, except for a foot within the coincidence tolerance of a vertex,
    // where the sharers' points (all within the coincidence tolerance) have distances equal to
    // round-off and the point may be off by up to the tolerance.
    void resolve_contacts(Vec3 center, double radius, std::span<const std::uint32_t> facets,
                          std::vector<MeshContact>& out) const;

  private:
    ClosestPoint closest_local(const Vec3& p, std::size_t k) const {
        return closest_point_on_triangle(p, local_[k]);
    }
    void weld_vertices(double tolerance);
    void build_grid();
    std::array<int, 3> cell_of(const Vec3& p) const;

    std::vector<Triangle> local_;  // vertices in the mesh frame
    std::vector<Vec3> normal_;
    std::vector<double> area_;
    double total_area_ = 0.0;
    Vec3 offset_;
    Vec3 bounds_lo_, bounds_hi_;
    double weld_tolerance_ = 0.0;
    double coincidence_tolerance_ = 0.0;

    std::vector<std::array<std::uint32_t, 3>> corner_vertex_;
    std::vector<std::uint32_t> vertex_start_;   // CSR: facets of vertex v at
    std::vector<std::uint32_t> vertex_facets_;  // [vertex_start_[v], vertex_start_[v + 1])

    // Uniform grid (in the mesh frame): every facet is listed in each cell its bounding box
    // overlaps. CSR layout, cells in x-fastest order.
    Vec3 grid_origin_;
    double cell_size_ = 1.0;
    std::array<int, 3> cells_{1, 1, 1};
    std::vector<std::uint32_t> cell_start_;
    std::vector<std::uint32_t> cell_facets_;
};

}  // namespace grainlab::boundary
