#pragma once
// Contact geometry of ellipses in the x-y plane (the bodies of a 2D sample, paper 003; z is
// ignored): the overlap, normal and contact point of two ellipses and of an ellipse against a
// line segment (a wall, a hopper side, a plug). A disc is the ellipse a = b.
//
// Method: the overlap is the penetration depth, the shortest translation that separates the
// two convex bodies (Cameron & Culley 1986). Along a unit direction n the bodies overlap by
//   g(n) = h_A(n) + h_B(-n) - n . (c_B - c_A),
// h the support function; they touch iff g(n) > 0 for every n (separating axis theorem),
// and the overlap is min_n g(n), the normal its minimiser (from A to B). An ellipse of
// semi-axes a, b at angle phi has h(n) = sqrt(n^T M n), M = R(phi) diag(a^2, b^2) R(phi)^T,
// smooth in the angle theta of n, with closed-form first and second derivatives; its
// support point is c + M n / h(n). The contact point is the midpoint of the two support
// points, the deepest points of each body in the other.
//
// Minimisation over theta: g is sampled at `samples` directions and refined by Newton's
// method on g'(theta) = 0 inside the bracket of the best sample (bisection where a Newton
// step leaves it); the two lowest sampled basins are refined, since a point deep inside an
// elongated ellipse has up to four foot points. Newton converges quadratically: 3 to 5
// iterations to |d theta| < 1e-14 from the best of 24 samples. With a guess (the normal of
// the last step, as a contact history keeps it) sampling is skipped: Newton from the guess,
// the sampled search only if the bracket about the guess holds no minimum. Cost: cold, 24
// evaluations of g (two square roots and a sine and cosine each) and two refinements of a
// few Newton steps; warm, one refinement and the bracket's two ends. A disc pair needs one
// square root: the cost of an ellipse contact is measured against it when the engine uses
// it (issue 21's performance figures).
//
// A segment is the degenerate ellipse of semi-axes (L/2, 0): its support function
// |n . (q - p)| / 2 has a kink at the face normal, where an ellipse resting on it takes its
// minimum; g is then the larger of the two end points' (smooth) functions, and the face
// normal is a candidate of its own.
#include <optional>

#include "grainlab/core/vec3.hpp"

namespace grainlab::contact {

struct Ellipse {
    Vec3 center;          // z ignored
    double a = 0.0;       // semi-axis along the body's own x' axis (m)
    double b = 0.0;       // the other semi-axis (m)
    double angle = 0.0;   // of x' from x, counter-clockwise (rad)
};

struct Segment {
    Vec3 p, q;  // end points, z ignored
};

struct PlanarContact {
    double overlap = 0.0;  // m, > 0
    Vec3 normal;           // unit, in the plane, from the first body towards the second
    Vec3 point;            // midway between the two bodies' deepest points
    double normal_angle = 0.0;  // of `normal` (rad): the guess for the next step
    // ellipse_segment_contact: the segment's end that is its deepest point (0: p, 1: q), or
    // -1 at its face.
    int segment_end = -1;
};

// The contact of two ellipses, or nothing when they do not overlap. `normal_angle_guess`:
// the last step's normal angle, if the pair touched then.
std::optional<PlanarContact> ellipse_contact(const Ellipse& first, const Ellipse& second,
                                             std::optional<double> normal_angle_guess = {});

// The contact of an ellipse and a segment (normal from the ellipse towards the segment).
std::optional<PlanarContact> ellipse_segment_contact(const Ellipse& ellipse,
                                                     const Segment& segment);

// Signed overlaps near a known normal, for a contact followed over a drift (the onset forces,
// engine/contact_onset.hpp): the minimum of g refined about `normal_angle` within a twelfth
// of a turn, without a search and without the bounding discs' test, so that it runs on through
// the contact's start and end: the overlap while the bodies overlap, minus their distance
// along the separating axis once they are apart. Of two ellipses, and of an ellipse and a
// point (a segment's end; a fixed disc of radius r is the point's value plus r).
double ellipse_overlap_near(const Ellipse& first, const Ellipse& second, double normal_angle);
double ellipse_point_overlap_near(const Ellipse& ellipse, const Vec3& point, double normal_angle);

// The ellipse's support function h(n) and support point for a unit direction in the plane.
double support_distance(const Ellipse& e, const Vec3& direction);
Vec3 support_point(const Ellipse& e, const Vec3& direction);

}  // namespace grainlab::contact
