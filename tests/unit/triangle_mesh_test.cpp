// Geometry of the triangle-mesh walls, each against a hand-computed value or a brute force:
//  - closest point on a triangle in each Voronoi region (face, 3 edges, 3 vertices) (1e-12);
//  - a sphere on the shared edge of two coplanar triangles, on a vertex shared by 4 or 6, and
//    anywhere over a rotated, translated flat grid of 200 triangles (centres snapped onto
//    edges and vertices or nudged off them by 1e-14..1e-6) has exactly one contact, whose
//    overlap and normal equal those of a single plane (1e-12);
//  - a sphere in the inside corner of two (three) box faces keeps two (three) contacts; one
//    beside a convex ridge touches the face only; one outside a convex box edge touches once;
//  - box areas 2(ab + bc + ca), normals into the box, a closed box's adjacency (8 vertices,
//    every edge shared by two facets);
//  - translation moves contacts rigidly; the result does not depend on the facets' order;
//  - candidate_facets equals a brute-force scan on a random mesh of 3000 facets.
#include "grainlab/boundary/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "grainlab/boundary/plane_wall.hpp"
#include "grainlab/core/errors.hpp"
#include "support/property_fixtures.hpp"

namespace grainlab::boundary {
namespace {

using Feature = ClosestPoint::Feature;
using testing::Random;
using testing::Rotation;

constexpr double tight = 1e-12;

void expect_near(const Vec3& a, const Vec3& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

std::vector<MeshContact> contacts_of(const TriangleMesh& mesh, Vec3 center, double radius) {
    std::vector<std::uint32_t> candidates;
    mesh.candidate_facets(center, radius, candidates);
    std::vector<MeshContact> contacts;
    mesh.resolve_contacts(center, radius, candidates, contacts);
    return contacts;
}

TEST(ClosestPointOnTriangle, EachVoronoiRegion) {
    const Triangle t{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    struct Case {
        Vec3 p, expected;
        Feature feature;
        int index;
    };
    const Case cases[] = {
        {{0.25, 0.25, 2.0}, {0.25, 0.25, 0.0}, Feature::face, 0},
        {{0.5, -1.0, 1.0}, {0.5, 0.0, 0.0}, Feature::edge, 0},   // ab
        {{1.0, 1.0, 3.0}, {0.5, 0.5, 0.0}, Feature::edge, 1},    // bc
        {{-2.0, 0.3, -1.0}, {0.0, 0.3, 0.0}, Feature::edge, 2},  // ca
        {{-1.0, -1.0, 0.5}, {0.0, 0.0, 0.0}, Feature::vertex, 0},
        {{2.0, -0.5, 0.0}, {1.0, 0.0, 0.0}, Feature::vertex, 1},
        {{-0.5, 2.0, 1.0}, {0.0, 1.0, 0.0}, Feature::vertex, 2},
    };
    for (const Case& c : cases) {
        const ClosestPoint cp = closest_point_on_triangle(c.p, t);
        expect_near(cp.point, c.expected, tight);
        EXPECT_EQ(cp.feature, c.feature);
        EXPECT_EQ(cp.index, c.index);
    }
    // A tilted triangle in the plane x + y + z = 1.
    const Triangle tilted{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const ClosestPoint face = closest_point_on_triangle({1, 1, 1}, tilted);
    expect_near(face.point, {1.0 / 3, 1.0 / 3, 1.0 / 3}, tight);
    EXPECT_EQ(face.feature, Feature::face);
    // (1, 1, -1) lies in the plane beyond edge ab: its foot is the middle of ab.
    const ClosestPoint edge = closest_point_on_triangle({1, 1, -1}, tilted);
    expect_near(edge.point, {0.5, 0.5, 0.0}, tight);
    EXPECT_EQ(edge.feature, Feature::edge);
    EXPECT_EQ(edge.index, 0);
}

TEST(TriangleMesh, SharedEdgeOfCoplanarTrianglesGivesOnePlaneContact) {
    // Two triangles of the unit square sharing the diagonal (0,0,0)-(1,1,0).
    const TriangleMesh mesh(TriangleMesh::rectangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
    ASSERT_EQ(mesh.facets_on_edge(0, 2).size(), 2u);  // edge ca of facet 0 is the diagonal
    const PlaneWall plane{"plane", {0, 0, 0}, {0, 0, 1}, {}, 0, {}};
    const double radius = 0.1;
    const Vec3 center{0.4, 0.4, 0.093};
    const auto contacts = contacts_of(mesh, center, radius);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].facet, 0u);
    EXPECT_EQ(contacts[0].feature, Feature::edge);
    EXPECT_NEAR(contacts[0].overlap, radius - plane.distance(center), tight);
    expect_near(contacts[0].normal, -plane.normal, tight);
    expect_near(contacts[0].point, {0.4, 0.4, 0.0}, tight);
}

TEST(TriangleMesh, VertexSharedByFourOrSixCoplanarTrianglesGivesOneContact) {
    for (int fan : {4, 6}) {
        std::vector<Triangle> triangles;
        for (int i = 0; i < fan; ++i) {
            const double a0 = 2 * std::numbers::pi * i / fan,
                         a1 = 2 * std::numbers::pi * (i + 1) / fan;
            triangles.push_back(
                {{0, 0, 0}, {std::cos(a0), std::sin(a0), 0}, {std::cos(a1), std::sin(a1), 0}});
        }
        const TriangleMesh mesh(triangles);
        EXPECT_EQ(mesh.facets_at_vertex(mesh.vertex_index(0, 0)).size(),
                  static_cast<std::size_t>(fan));
        EXPECT_EQ(mesh.vertex_count(), static_cast<std::size_t>(fan + 1));
        const double radius = 0.2, height = 0.15;
        const auto contacts = contacts_of(mesh, {0, 0, height}, radius);
        ASSERT_EQ(contacts.size(), 1u) << fan << " triangles";
        EXPECT_EQ(contacts[0].facet, 0u);
        EXPECT_EQ(contacts[0].feature, Feature::vertex);
        EXPECT_NEAR(contacts[0].overlap, radius - height, tight);
        expect_near(contacts[0].normal, {0, 0, -1}, tight);
    }
}

// A flat n x n grid of unit squares, each split by rectangle() along the same diagonal, so
// every interior vertex is shared by six triangles and every interior edge by two.
std::vector<Triangle> flat_grid(int n) {
    std::vector<Triangle> triangles;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const auto square =
                TriangleMesh::rectangle({double(i), double(j), 0}, {1, 0, 0}, {0, 1, 0});
            triangles.insert(triangles.end(), square.begin(), square.end());
        }
    return triangles;
}

TEST(TriangleMesh, AnySphereOverARotatedFlatGridHasOnePlaneContact) {
    Random rng(20240603);
    const int n = 10;
    for (int trial = 0; trial < 20; ++trial) {
        const Rotation rotation = Rotation::random(rng);
        const Vec3 shift = rng.in_cube(5.0);
        std::vector<Triangle> triangles = flat_grid(n);
        for (Triangle& t : triangles)
            t = {rotation(t.a) + shift, rotation(t.b) + shift, rotation(t.c) + shift};
        // Odd trials weld exact positions only: round-off must still not split a contact.
        const TriangleMesh mesh(triangles, trial % 2 == 0 ? 1e-9 : 0.0);
        ASSERT_EQ(mesh.vertex_count(), static_cast<std::size_t>((n + 1) * (n + 1)));
        const Vec3 normal = rotation({0, 0, 1});
        for (int s = 0; s < 200; ++s) {
            // Inside the grid, away from its border; snapped onto a grid line, the diagonal
            // or a vertex, then perhaps nudged off it by a tiny amount.
            double x = rng.uniform(1.5, n - 1.5), y = rng.uniform(1.5, n - 1.5);
            switch (s % 5) {
                case 1:
                    x = std::round(x);
                    break;
                case 2:
                    x = std::round(x), y = std::round(y);
                    break;
                case 3:
                    y = std::floor(y) + (x - std::floor(x));
                    break;  // on a diagonal
                default:
                    break;
            }
            if (s % 2 == 1)
                x += std::pow(10.0, rng.uniform(-14, -6)) * (rng.uniform() < 0.5 ? -1 : 1);
            const double radius = rng.uniform(0.05, 0.6);
            const double height = radius * rng.uniform(0.05, 0.99);
            const Vec3 foot = rotation({x, y, 0}) + shift;
            const Vec3 center = foot + normal * height;
            const auto contacts = contacts_of(mesh, center, radius);
            ASSERT_EQ(contacts.size(), 1u) << "trial " << trial << " sample " << s;
            EXPECT_NEAR(contacts[0].overlap, radius - height, tight);
            // Within the coincidence tolerance of a vertex the sharers' points are one contact and
            // cannot be told apart by distance (it differs by the square of their spread), so
            // the point may be off by that tolerance; elsewhere it is the exact foot.
            const double tol = mesh.coincidence_tolerance();
            const bool near_vertex = std::hypot(x - std::round(x), y - std::round(y)) <= tol;
            expect_near(contacts[0].normal, -normal, near_vertex ? tol / height + tight : tight);
            expect_near(contacts[0].point, foot, near_vertex ? tol + tight : 1e-12 * n);
        }
    }
}

TEST(TriangleMesh, InsideCornerOfBoxFacesKeepsOneContactPerFace) {
    const TriangleMesh box(TriangleMesh::box_faces({0, 0, 0}, {1, 1, 1}));
    const double radius = 0.1;
    // Floor (z = 0) and wall (x = 0).
    auto two = contacts_of(box, {0.08, 0.5, 0.07}, radius);
    ASSERT_EQ(two.size(), 2u);
    std::sort(two.begin(), two.end(), [](auto& p, auto& q) { return p.overlap < q.overlap; });
    EXPECT_NEAR(two[0].overlap, 0.02, tight);
    expect_near(two[0].normal, {-1, 0, 0}, tight);
    EXPECT_NEAR(two[1].overlap, 0.03, tight);
    expect_near(two[1].normal, {0, 0, -1}, tight);
    for (const auto& c : two) EXPECT_EQ(c.feature, Feature::face);
    // Three faces at the corner.
    const auto three = contacts_of(box, {0.05, 0.06, 0.07}, radius);
    ASSERT_EQ(three.size(), 3u);
    double overlap_sum = 0.0;
    for (const auto& c : three) overlap_sum += c.overlap;
    EXPECT_NEAR(overlap_sum, 0.05 + 0.04 + 0.03, tight);
}

TEST(TriangleMesh, ConvexBoxEdgeTouchedFromOutsideGivesOneContact) {
    const TriangleMesh box(TriangleMesh::box_faces({0, 0, 0}, {1, 1, 1}));
    const double radius = 0.1;
    const auto contacts = contacts_of(box, {-0.05, 0.3, -0.04}, radius);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].feature, Feature::edge);
    EXPECT_NEAR(contacts[0].overlap, radius - std::sqrt(0.05 * 0.05 + 0.04 * 0.04), tight);
    expect_near(contacts[0].point, {0, 0.3, 0}, tight);
}

TEST(TriangleMesh, RidgeAndValleyKeepOnlyTrueMinima) {
    // Convex ridge along y: facet pair A (x > 0, z = -x/2) and B (x < 0, z = x/2).
    std::vector<Triangle> ridge = TriangleMesh::rectangle({0, 0, 0}, {1, 0, -0.5}, {0, 1, 0});
    const auto b = TriangleMesh::rectangle({0, 0, 0}, {0, 1, 0}, {-1, 0, -0.5});
    ridge.insert(ridge.end(), b.begin(), b.end());
    const TriangleMesh roof(ridge);
    // Beside the ridge: the foot on A is interior; B's closest point is the ridge edge, which
    // also lies on A and is farther, so it is no contact.
    const Vec3 center{0.3, 0.5, 0.1};
    const double distance_a = (0.1 + 0.5 * 0.3) / std::sqrt(1.25);
    const auto beside = contacts_of(roof, center, 0.35);
    ASSERT_EQ(beside.size(), 1u);
    EXPECT_LT(beside[0].facet, 2u);
    EXPECT_EQ(beside[0].feature, Feature::face);
    EXPECT_NEAR(beside[0].overlap, 0.35 - distance_a, tight);
    // Straight above the ridge: one edge contact.
    const auto above = contacts_of(roof, {0, 0.5, 0.2}, 0.3);
    ASSERT_EQ(above.size(), 1u);
    EXPECT_NEAR(above[0].overlap, 0.1, tight);

    // Mirror it into a valley (z -> -z; the reflection turns the normals over, so they
    // point up again): a sphere straight above the valley line touches both slopes.
    std::vector<Triangle> valley;
    for (const Triangle& t : ridge)
        valley.push_back({{t.a.x, t.a.y, -t.a.z}, {t.b.x, t.b.y, -t.b.z}, {t.c.x, t.c.y, -t.c.z}});
    const TriangleMesh trough(valley);
    EXPECT_GT(trough.facet_normal(0).z, 0.0);
    const double radius = 0.3, height = 0.2;
    const auto both = contacts_of(trough, {0, 0.5, height}, radius);
    ASSERT_EQ(both.size(), 2u);
    for (const auto& c : both) {
        EXPECT_EQ(c.feature, Feature::face);
        EXPECT_NEAR(c.overlap, radius - height / std::sqrt(1.25), tight);
    }
}

TEST(TriangleMesh, BoxAreasNormalsAndAdjacency) {
    const Vec3 lo{0.5, -1.0, 2.0}, hi{1.5, 1.0, 5.0};  // sides 1, 2, 3
    const TriangleMesh box(TriangleMesh::box_faces(lo, hi));
    ASSERT_EQ(box.size(), 12u);
    EXPECT_NEAR(box.total_area(), 2 * (1 * 2 + 2 * 3 + 3 * 1), 1e-12 * 22);
    const Vec3 middle = (lo + hi) * 0.5;
    for (std::size_t k = 0; k < box.size(); ++k) {
        const Triangle t = box.facet(k);
        const Vec3 n = box.facet_normal(k);
        EXPECT_NEAR(norm(n), 1.0, tight);
        EXPECT_GT(dot(n, middle - (t.a + t.b + t.c) * (1.0 / 3)), 0.0) << "facet " << k;
        EXPECT_NEAR(std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)}), 1.0, tight);
        for (int e = 0; e < 3; ++e) EXPECT_EQ(box.facets_on_edge(k, e).size(), 2u);
    }
    EXPECT_EQ(box.vertex_count(), 8u);
    for (int axis = 0; axis < 3; ++axis)
        for (auto side : {TriangleMesh::Side::low, TriangleMesh::Side::high}) {
            const TriangleMesh face(TriangleMesh::box_face(lo, hi, axis, side));
            const Vec3 size = hi - lo;
            EXPECT_NEAR(face.total_area(), size[(axis + 1) % 3] * size[(axis + 2) % 3], tight);
            Vec3 expected;
            expected[axis] = side == TriangleMesh::Side::low ? 1.0 : -1.0;
            expect_near(face.facet_normal(0), expected, tight);
            expect_near(face.facet_normal(1), expected, tight);
        }
    EXPECT_THROW(TriangleMesh::box_face(lo, hi, 3, TriangleMesh::Side::low), InputError);
    EXPECT_THROW(TriangleMesh::box_face(hi, lo, 0, TriangleMesh::Side::low), InputError);
}

TEST(TriangleMesh, RejectsEmptyAndDegenerateFacets) {
    EXPECT_THROW(TriangleMesh({}), InputError);
    try {
        TriangleMesh({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}});
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("facet 1"), std::string::npos) << e.what();
    }
}

TEST(TriangleMesh, TranslationMovesContactsRigidlyAndOrderDoesNotMatter) {
    Random rng(7);
    TriangleMesh box(TriangleMesh::box_faces({0, 0, 0}, {1, 1, 1}));
    const Vec3 center{0.06, 0.5, 0.05};
    const double radius = 0.1;
    const auto before = contacts_of(box, center, radius);
    const Vec3 d{0.3, -0.2, 1.7};
    box.translate(d);
    expect_near(box.bounds_lo(), d, tight);
    expect_near(box.bounds_hi(), Vec3(1, 1, 1) + d, tight);
    expect_near(box.facet(0).a, TriangleMesh::box_faces({0, 0, 0}, {1, 1, 1})[0].a + d, tight);
    const auto after = contacts_of(box, center + d, radius);
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i) {
        EXPECT_EQ(after[i].facet, before[i].facet);
        EXPECT_NEAR(after[i].overlap, before[i].overlap, tight);
        expect_near(after[i].normal, before[i].normal, tight);
        expect_near(after[i].point, before[i].point + d, tight);
    }
    // Reversed candidate order: the same contacts, bit for bit.
    std::vector<std::uint32_t> all(box.size());
    for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
    std::vector<MeshContact> forward, backward;
    box.resolve_contacts(center + d, radius, all, forward);
    std::reverse(all.begin(), all.end());
    box.resolve_contacts(center + d, radius, all, backward);
    ASSERT_EQ(forward.size(), backward.size());
    for (std::size_t i = 0; i < forward.size(); ++i) {
        EXPECT_EQ(forward[i].facet, backward[i].facet);
        EXPECT_EQ(forward[i].overlap, backward[i].overlap);
        EXPECT_EQ(forward[i].point, backward[i].point);
    }
}

TEST(TriangleMesh, CandidateFacetsEqualBruteForce) {
    Random rng(99);
    std::vector<Triangle> triangles;
    for (int k = 0; k < 3000; ++k) {
        const Vec3 a = rng.in_cube(1.0);
        const double size = k % 100 == 0 ? 0.8 : 0.05;  // a few large facets among small ones
        triangles.push_back({a, a + rng.direction() * size, a + rng.direction() * size});
    }
    TriangleMesh mesh(triangles);
    mesh.translate({0.25, 0.5, -0.125});
    std::vector<std::uint32_t> found;
    std::size_t total = 0;
    for (int q = 0; q < 500; ++q) {
        const Vec3 center = rng.in_cube(1.3) + mesh.offset();
        const double reach = rng.uniform(0.0, q % 50 == 0 ? 2.0 : 0.15);
        mesh.candidate_facets(center, reach, found);
        std::vector<std::uint32_t> brute;
        for (std::uint32_t k = 0; k < mesh.size(); ++k)
            if (norm(closest_point_on_triangle(center, mesh.facet(k)).point - center) <= reach)
                brute.push_back(k);
        ASSERT_EQ(found, brute) << "query " << q;
        total += found.size();
    }
    EXPECT_GT(total, 500u);  // the queries do find facets
}

}  // namespace
}  // namespace grainlab::boundary
