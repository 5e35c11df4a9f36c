#pragma once
// Rose diagrams of the contacts in the x-y, x-z and y-z planes (paper 002, Figs 8, 10, 11).
//
// Each contact direction (branch vector) is projected on the plane; its orientation is the
// angle of the projection from the plane's first axis (x for x-y and x-z, y for y-z),
// folded into [0, 180) degrees since a direction and its opposite are the same contact, and
// binned in 18 bins of 10 degrees: bin k holds [10 k, 10 (k + 1)) degrees. A contact normal to
// the plane has no projection and is left out of that plane's diagram.
//
// Per bin: the number of contacts, the mean |F_n|, the mean |F_t|, the mean |F_t| / |F_n|
// (over the contacts with |F_n| > 0), the number sliding and the sliding fraction, and the
// total accumulated frictional dissipation (sum of E_f_j, paper 002, eq 30).
//
// The anisotropy of the dissipation is measured by the coefficient of variation of the 36
// bins of the x-z and y-z diagrams (paper 002, Fig 9): 0 when all bins are alike. In 2D the
// contacts lie in the x-y plane, and the measure is of its 18 bins.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "grainlab/analysis/contact_set.hpp"

namespace grainlab::analysis {

enum class RosePlane { xy, xz, yz };

struct RoseBin {
    std::size_t contacts = 0;
    std::size_t sliding = 0;
    double mean_normal_force = 0.0;
    double mean_tangential_force = 0.0;
    double mean_force_ratio = 0.0;  // mean |F_t| / |F_n|
    double sliding_fraction = 0.0;
    double friction_dissipation = 0.0;  // J, summed over the bin's contacts
};

struct RoseDiagram {
    static constexpr std::size_t bin_count = 18;
    static constexpr double bin_width_degrees = 180.0 / bin_count;
    RosePlane plane = RosePlane::xy;
    std::array<RoseBin, bin_count> bins{};
    std::size_t contacts = 0;  // binned (excludes those normal to the plane)
};

// Orientation in [0, 180) degrees of `direction` projected on `plane`; negative when the
// projection vanishes.
double rose_angle_degrees(const Vec3& direction, RosePlane plane);

// Reads every column of the contact set.
RoseDiagram rose_diagram(const ContactSet& contacts, RosePlane plane);

// The three planes, in the order x-y, x-z, y-z.
std::array<RoseDiagram, 3> rose_diagrams(const ContactSet& contacts);

// One value per bin of each diagram, in order: e.g. the 36 dissipation bins of x-z and y-z.
std::vector<double> bin_values(std::span<const RoseDiagram> diagrams, double RoseBin::*quantity);
std::vector<double> bin_values(std::span<const RoseDiagram> diagrams,
                               std::size_t RoseBin::*count);

// c_v of the frictional-dissipation bins of the given diagrams (paper 002, Fig 9): in 3D the
// 36 bins of the x-z and y-z diagrams, in 2D the 18 of the x-y diagram, the plane's.
double dissipation_anisotropy(std::span<const RoseDiagram> planes);

// c_v of the contact-count bins of the given diagrams: the anisotropy of the contact
// orientations themselves (Fig 10, left column), in the measure of Fig 9.
double contact_anisotropy(std::span<const RoseDiagram> planes);

}  // namespace grainlab::analysis
