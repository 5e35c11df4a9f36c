#pragma once
// Second-order fabric tensor of the contact directions (Satake 1982; paper 002, eq 38),
// normalised by the number of contacts so that its trace is 1:
//
//     Phi_pq = (1 / N_c) sum_j n_p^j n_q^j,   n^j the unit contact normal (or branch vector)
//
// and the deviatoric fabric, the difference between its largest and smallest eigenvalues
// (paper 002, Fig 12): 0 for an isotropic set, 1 when every contact is along one axis. Paper
// 002 also reports the sliding deviatoric fabric, computed over the sliding contacts only.
#include <array>
#include <cstddef>
#include <span>

#include "grainlab/analysis/contact_set.hpp"
#include "grainlab/analysis/principal_values.hpp"

namespace grainlab::analysis {

struct Fabric {
    Tensor3 tensor{};                     // Phi, row-major; zero without contacts
    std::array<double, 3> eigenvalues{};  // largest first
    double deviatoric = 0.0;              // largest - smallest eigenvalue
    std::size_t contacts = 0;             // N_c used
};

// Over all directions. Zero-length directions are skipped (they have no orientation).
Fabric fabric(std::span<const Vec3> directions);

// Over the contacts flagged sliding (reads direction and sliding).
Fabric sliding_fabric(const ContactSet& contacts);

// The deviatoric fabric in the plane (2D): the directions lie in x-y, the tensor's z
// eigenvalue is 0, and the difference of the plane's two, phi_1 - phi_2, is 0 for a set
// isotropic in the plane and 1 when every contact is along one axis.
inline double planar_deviatoric(const Fabric& f) { return f.eigenvalues[0] - f.eigenvalues[1]; }

}  // namespace grainlab::analysis
