#pragma once
// The normal force of a particle pair in the step where its contact starts or ends, set so
// that the discrete work of that force equals the strain energy the contact stores or gives
// back (docs/theory/energy-ledger.md, "Contacts that start or end within a step").
//
// Velocity Verlet applies the force F_n of step n in the kicks on either side of x_n, and its
// work over the run is the trapezoidal sum of F against the overlap. Where the contact is
// closed throughout, that sum is exact for the linear law; a contact that starts between
// steps n-1 and n has F_{n-1} = 0 but the closed-form energy E(a_n), so the sum misses
// 1/2 F_n |a_{n-1}|: a loss of O(k (v dt)^2) at every collision, the same gain at every
// separation, which the ledger reports as error (each of order (omega dt)^2 of the
// collision's energy). The terms the onset force enters are 1/2 F_n (a_{n+1} - a_{n-1});
// asking them to add up to the stored energy gives, with the law's F(a) and E(a),
//   start: 1/2 F_n (a_{n+1} - a_{n-1}) = E(a_{n+1}) - 1/2 F(a_{n+1}) (a_{n+1} - a_n)
//   end:   1/2 F_n (a_{n+1} - a_{n-1}) = -E(a_{n-1}) - 1/2 F(a_{n-1}) (a_n - a_{n-1})
// (for the linear law: F_n = k a_n a_{n+1} / (a_{n+1} - a_{n-1}), and at the end
// k a_{n-1} a_n / (a_{n-1} - a_{n+1})). a_{n-1} follows from the drift that just ended
// (x_{n-1} = x_n - dt v_{n-1/2}, the radii before their growth increment); a_{n+1} is that of
// the coming drift, which F_n itself drives: v_{n+1/2} = v_{n-1/2} + dt (F + damping) / m
// with every other force of the two bodies as summed, so the equation is solved for F_n by
// the secant method (a few iterations: it is nearly linear in F_n). The change of F_n acts
// along the normal on both bodies (momentum is kept) and passes through their centres (no
// moment), and is given to the growth force and the stress sum as the force itself would.
// Where the solution would not keep the contact closed (start) or open (end) over the coming
// drift, or needs a pull, the law's force stays.
#include <cstdint>
#include <vector>

#include "grainlab/boundary/wall_motion.hpp"
#include "grainlab/core/particles.hpp"
#include "grainlab/core/vec3.hpp"
#include "grainlab/engine/contact_tally.hpp"
#include "grainlab/engine/damping.hpp"

namespace grainlab::engine {

// A 2D ellipse's contact (contact/ellipse_geometry.hpp): its force acts at the contact point,
// off the line of centres, so a change of it turns the bodies too, and its overlap at the
// poses a drift back and ahead is found again from the shapes near the present normal.
struct EllipseOnset {
    enum class Kind : std::uint8_t {
        none,  // a sphere or a disc: the formulas of the centres
        pair,  // two ellipses
        face,  // a plane wall or a segment's face: the normal stays, `feature` a point on it
        point  // a segment's end or a fixed disc: `feature` its centre, `feature_radius` 0 or r
    };
    Kind kind = Kind::none;
    Vec3 lever_i{}, lever_j{};  // from each centre to the contact point
    double normal_angle = 0.0;  // of the present normal
    Vec3 feature{};
    double feature_radius = 0.0;
};

// A contact that starts this step, or may end within the coming drift: of a particle pair,
// or of a particle and a wall (whose motion over the coming drift is its present one).
struct ContactOnset {
    static constexpr std::uint32_t wall = ~std::uint32_t{0};
    std::uint32_t i, j;     // storage indices (j = wall for a wall); the normal runs from i to j
    Vec3 normal;
    Vec3 branch;            // pairs: x_j + shift - x_i
    // Pairs: the affine velocity of j relative to i in a deforming cell (else zero); walls:
    // the surface velocity at the contact.
    Vec3 other_velocity;
    double overlap;         // a_n
    double elastic_force;   // F(a_n) of the law, without its dashpot
    bool starts;            // pairs: no contact at the last step (a fresh history)
    // Walls: the wall's number (planes, cylinders, meshes), its summed force on the
    // particles, the contact's radial direction and how the surface curves
    // (boundary::WallContactPoint).
    std::int32_t wall_number = -1;
    boundary::GeneralizedForce* wall_force = nullptr;
    Vec3 radial{};
    double curvature = 0.0;
    Vec3 curvature_axis{};
    double change = 0.0;  // solved: the onset force less the law's
    EllipseOnset ellipse{};
};

// The wall contacts' onsets of a step: scratch, so that a copy of a simulation starts
// empty (as ChunkSweep's pair onsets do) rather than holding pointers into another's walls.
struct WallOnsets {
    std::vector<ContactOnset> items;
    WallOnsets() = default;
    WallOnsets(const WallOnsets&) {}
    WallOnsets& operator=(const WallOnsets& other) {
        if (this != &other) items.clear();
        return *this;
    }
    WallOnsets(WallOnsets&&) noexcept = default;
    WallOnsets& operator=(WallOnsets&&) noexcept = default;
};

// What the coming drift will do besides the forces: the radii's growth increments (of the
// drift that ended and of the next one, by storage index; empty without growth) and the body
// damping the forces will get.
struct OnsetMotion {
    double time_step;
    const std::vector<double>* last_increment;  // dr of the drift that just ended
    const std::vector<double>* next_increment;  // dr the coming drift will add
    DampingSettings damping;
};

// The change of a wall contact's overlap when the particle's centre moves by `dx` relative
// to the surface: the normal part, less the curvature's, to second order in dx.
double wall_overlap_change(const boundary::WallContactPoint& point, const Vec3& dx);

// Whether wall contact `point` of particle i, moving at `velocity`, might have started at
// this step or end within the next two.
bool wall_onset_candidate(const boundary::WallContactPoint& point, const Vec3& velocity,
                          std::uint32_t i, const OnsetMotion& m);

// Solves the onset force of each contact of `onsets` on the summed forces of `p` (before the
// body damping is added), every one on the sums as the force loops left them, so that the
// outcome does not depend on the contacts' order; stores it as `change`, zero where the law's
// force stays. `overlap_exponent` is the law's: F = c a^q (1 linear, 3/2 Hertz).
void solve_onset_forces(std::vector<ContactOnset>& onsets, double overlap_exponent,
                        const OnsetMotion& motion, const ParticleStore& p);

// Adds the solved changes to the forces of `p`, the walls' sums, `growth_force` (may be null)
// and the tally's stress sum.
void apply_onset_forces(const std::vector<ContactOnset>& onsets, ParticleStore& p,
                        std::vector<double>* growth_force, ContactTally& tally, bool stress);

}  // namespace grainlab::engine
