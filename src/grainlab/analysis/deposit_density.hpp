#pragma once
// The density of a deposit in a mold as paper 003 measures it (section 4.3, Table 4.1): "the
// density of the sample up to a height was determined by adding up the total area of particles
// up to that height and dividing by the total area (height times width of the mold). The
// values shown in the table are the average values of the densities up to the centers of 200 of
// the particles above the center of the deposit."
//
// Here (docs/theory/two-dimensions.md, "The density of a deposit"):
//   D(h) = sum_i A_i F((h - y_i) / h_i) / (w h),
// h counted from the mold's floor, A_i the particle's area, y_i its centre's height, h_i its
// half-height (its support distance along y: sqrt(a^2 sin^2 phi + b^2 cos^2 phi) for an
// ellipse, r for a disc) and F the share of its area below a line at t = (h - y_i) / h_i of
// its half-height above its centre. An ellipse is the affine image of a disc, which keeps
// shares of area, so F is the unit disc's:
//   F(t) = (t sqrt(1 - t^2) + asin t + pi / 2) / pi  on [-1, 1], 0 below, 1 above.
// The particles counted are those whose centres are in the mold (between its walls, above its
// floor, below its walls' top); the deposit's centre is the median of their heights; D is the mean
// of D(h) at the heights of the `heights` particles next above it (fewer if the deposit has fewer).
#include <cstddef>
#include <optional>

#include "grainlab/core/particles.hpp"

namespace grainlab::analysis {

struct MoldSection {
    double floor = 0.0;  // y of the mold's floor (m)
    double left = 0.0;   // x of its walls (m)
    double right = 0.0;
    double top = 0.0;  // y of its walls' top (m)
};

struct DepositDensity {
    double solids_fraction = 0.0;  // D, the mean of D(h) (paper 003: "% solids" / 100)
    std::size_t particles = 0;     // in the mold
    std::size_t heights = 0;       // the D(h) averaged
    double median_height = 0.0;    // of the centres above the floor (m)
};

// Share of a unit disc's area below the line at t (of its radius) above its centre.
double disc_area_below(double t);

// Nothing when fewer than two particles are in the mold.
std::optional<DepositDensity> deposit_density(const ParticleStore& p, const MoldSection& mold,
                                              std::size_t heights);

}  // namespace grainlab::analysis
