// Outlines of the plane (boundary/planar_outline.hpp): a disc's contact with a segment is
// exact (its closest point), an ellipse's the pair's penetration depth, a fixed disc touched
// as a disc; one contact per local minimum of the distance: two in a concave corner, one on a
// straight joint or beside a convex corner, none from a removed wall; bad outlines refused.
#include "grainlab/boundary/planar_outline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grainlab/boundary/mesh_wall.hpp"
#include "grainlab/core/errors.hpp"

namespace {

using namespace grainlab;
using boundary::OutlineContact;
using boundary::PlanarOutline;
using Polyline = std::vector<Vec3>;

std::vector<OutlineContact> disc_contacts(const PlanarOutline& o, Vec3 c, double r) {
    std::vector<std::uint32_t> near;
    std::vector<OutlineContact> out;
    o.candidate_features(c, r, near);
    o.resolve_disc(c, r, near, out);
    return out;
}

std::vector<OutlineContact> ellipse_contacts(const PlanarOutline& o, const contact::Ellipse& e) {
    std::vector<std::uint32_t> near;
    std::vector<OutlineContact> out;
    o.candidate_features(e.center, e.a, near);
    o.resolve_ellipse(e, near, out);
    return out;
}

TEST(PlanarOutline, ADiscTouchesASegmentAtItsClosestPoint) {
    const PlanarOutline o({Polyline{{0, 0, 0}, {1, 0, 0}}}, {});
    auto c = disc_contacts(o, {0.3, 0.009, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, OutlineContact::Kind::face);
    EXPECT_NEAR(c[0].overlap, 0.001, 1e-16);
    EXPECT_EQ(c[0].normal.y, -1.0);  // from the disc towards the segment
    EXPECT_EQ(c[0].curvature, 0.0);
    EXPECT_EQ(o.face_normal(0).y, 1.0);  // the left of the direction of travel
    // Beyond the end: the end point, the normal turning about it (curvature 1 / distance).
    c = disc_contacts(o, {1.006, 0.006, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, OutlineContact::Kind::end);
    EXPECT_EQ(c[0].end, 1);
    EXPECT_NEAR(c[0].overlap, 0.01 - 0.006 * std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(c[0].curvature, 1.0 / (0.006 * std::sqrt(2.0)), 1e-9);
    EXPECT_TRUE(disc_contacts(o, {0.3, 0.0101, 0}, 0.01).empty());
    EXPECT_TRUE(disc_contacts(o, {0.3, -0.009, 0}, 0.01).size() == 1u);  // two-sided
    EXPECT_EQ(o.total_length(), 1.0);
}

TEST(PlanarOutline, OneContactPerMinimumAtTheVerticesOfAPolyline) {
    // A straight polyline with a joint at x = 0.5: a disc on the joint touches once.
    const PlanarOutline straight({Polyline{{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}}}, {});
    auto c = disc_contacts(straight, {0.5, 0.009, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].overlap, 0.001, 1e-16);
    // A V (concave from above): a disc in its corner touches both sides.
    const double s = std::sqrt(0.5);
    const PlanarOutline vee({Polyline{{-1, 1, 0}, {0, 0, 0}, {1, 1, 0}}}, {});
    c = disc_contacts(vee, {0, 0.01 / s - 0.001, 0}, 0.01);
    ASSERT_EQ(c.size(), 2u);
    for (const auto& k : c) {
        EXPECT_EQ(k.kind, OutlineContact::Kind::face);
        EXPECT_NEAR(k.overlap, 0.001 * s, 1e-15);
    }
    // The same V from below is a convex ridge: a disc beside it touches the face, not the
    // vertex it is also within reach of.
    c = disc_contacts(vee, {0.006, -0.002, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, OutlineContact::Kind::face);
    EXPECT_EQ(c[0].feature, 1u);
    EXPECT_NEAR(c[0].overlap, 0.01 - 0.008 * s, 1e-15);
    // Right under the vertex both sides reach it at their ends: one contact.
    c = disc_contacts(vee, {0, -0.008, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, OutlineContact::Kind::end);
    EXPECT_NEAR(c[0].overlap, 0.002, 1e-15);
    // Two polylines meeting end to end share their vertex as one polyline's segments do.
    const PlanarOutline halves({Polyline{{-1, 1, 0}, {0, 0, 0}}, Polyline{{1, 1, 0}, {0, 0, 0}}},
                               {});
    c = disc_contacts(halves, {0, -0.008, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].overlap, 0.002, 1e-15);
    c = disc_contacts(halves, {0.006, -0.002, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, OutlineContact::Kind::face);
    // A closed square joins its last segment to its first.
    const PlanarOutline square({Polyline{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}}},
                               {});
    c = disc_contacts(square, {-0.005, -0.005, 0}, 0.01);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].overlap, 0.01 - 0.005 * std::sqrt(2.0), 1e-15);
}

TEST(PlanarOutline, AnEllipseTouchesAsItsSupportPointAndAsADiscWhenRound) {
    const PlanarOutline o({Polyline{{-1, 0, 0}, {1, 0, 0}}}, {});
    // At any angle on the face: overlap = h(-y) - y_c, h the support distance.
    for (const double phi : {0.0, 0.4, 1.1, 2.0}) {
        const contact::Ellipse e{{0.1, 0.0025, 0}, 0.004, 0.003, phi};
        const double h = std::sqrt(0.004 * 0.004 * std::sin(phi) * std::sin(phi) +
                                   0.003 * 0.003 * std::cos(phi) * std::cos(phi));
        const auto c = ellipse_contacts(o, e);
        ASSERT_EQ(c.size(), 1u) << phi;
        EXPECT_NEAR(c[0].overlap, h - 0.0025, 1e-14) << phi;
        EXPECT_NEAR(c[0].normal.y, -1.0, 1e-14) << phi;
        EXPECT_EQ(c[0].kind, OutlineContact::Kind::face);
    }
    // A round ellipse against the end point and a fixed disc: the disc's overlaps.
    const PlanarOutline wire({Polyline{{0, 0, 0}, {1, 0, 0}}}, {{{0.5, 0.5, 0}, 0.001}});
    const auto end = ellipse_contacts(wire, {{-0.002, 0.001, 0}, 0.003, 0.003, 0.7});
    ASSERT_EQ(end.size(), 1u);
    EXPECT_EQ(end[0].kind, OutlineContact::Kind::end);
    EXPECT_NEAR(end[0].overlap, 0.003 - std::sqrt(0.000005), 1e-12);
    const auto disc = ellipse_contacts(wire, {{0.5, 0.5035, 0}, 0.003, 0.003, 0.2});
    ASSERT_EQ(disc.size(), 1u);
    EXPECT_EQ(disc[0].kind, OutlineContact::Kind::disc);
    EXPECT_NEAR(disc[0].overlap, 0.0005, 1e-12);
    EXPECT_NEAR(disc[0].normal.y, -1.0, 1e-12);
    const auto as_disc = disc_contacts(wire, {0.5, 0.5035, 0}, 0.003);
    ASSERT_EQ(as_disc.size(), 1u);
    EXPECT_NEAR(as_disc[0].overlap, 0.0005, 1e-15);
    EXPECT_NEAR(as_disc[0].curvature, 1.0 / 0.0035, 1e-9);
}

TEST(PlanarOutline, AMeshWallOfAnOutlineMovesRemovesAndMeasuresLengths) {
    boundary::MeshWall plate("plate", PlanarOutline({Polyline{{0.1, 0.2, 0}, {0, 0.2, 0}}}, {}), 0);
    // Flat along y, facing down (the left of its travel towards -x): a platen.
    const auto face = plate.aligned_face();
    ASSERT_TRUE(face.has_value());
    EXPECT_EQ(face->axis, 1);
    EXPECT_EQ(face->sign, -1);
    EXPECT_NEAR(face->position, 0.2, 1e-16);
    EXPECT_EQ(plate.servo_axis.y, -1.0);
    EXPECT_NEAR(plate.total_area(), 0.1, 1e-16);  // per unit thickness
    plate.move({{0, -0.01, 0}, 0.0});
    std::vector<std::uint32_t> near;
    plate.features_near({0.05, 0.185, 0}, 0.006, near);
    ASSERT_EQ(near.size(), 1u);
    std::vector<boundary::FeatureContact> out;
    plate.contacts({0.05, 0.185, 0}, 0.006, near, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR(out[0].point.overlap, 0.001, 1e-15);
    plate.removed = true;
    plate.contacts({0.05, 0.185, 0}, 0.006, near, out);
    EXPECT_TRUE(out.empty());
    plate.features_near({0.05, 0.185, 0}, 0.006, near);
    EXPECT_TRUE(near.empty());
}

TEST(PlanarOutline, BadOutlinesAreRefusedNamingWhatIsWrong) {
    const auto message = [](std::vector<Polyline> lines, std::vector<boundary::OutlineDisc> discs) {
        try {
            PlanarOutline o(std::move(lines), std::move(discs));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message({Polyline{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}}, {})
                  .find("polyline 0: segment 1 from (1, 0) m to (1, 0) m has zero length"),
              std::string::npos);
    EXPECT_NE(message({Polyline{{0, 0, 0}}}, {}).find("polyline 0 has 1 point(s)"),
              std::string::npos);
    EXPECT_NE(message({}, {{{0, 0, 0}, 0.0}}).find("disc 0"), std::string::npos);
    EXPECT_NE(message({Polyline{{0, NAN, 0}, {1, 0, 0}}}, {}).find("not finite"),
              std::string::npos);
    EXPECT_NE(message({}, {}).find("at least one"), std::string::npos);
    EXPECT_NE(message({Polyline{{0, 0, 0}, {1, 0, 0}}, Polyline{{0, 0, 0}, {0, 1, 0}},
                       Polyline{{0, 0, 0}, {-1, -1, 0}}},
                      {})
                  .find("three or more segments end at (0, 0) m"),
              std::string::npos);
}

}  // namespace
