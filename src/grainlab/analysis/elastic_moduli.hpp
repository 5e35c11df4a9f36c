#pragma once
// Small-strain elastic parameters of a sample, as paper 002 measures them before using them
// to split strains into elastic and plastic parts (eqs 21-22):
//
// - shear modulus from a small deviatoric probe: G is one third of the least-squares slope
//   of q against eps_q, G = dq / (3 d eps_q);
// - swelling index from an isotropic load-unload: kappa is the negative slope of the
//   unloading line in e : ln p' space, e = e_k - kappa ln p' (least squares over the samples
//   from the largest p' on, while p' falls).
#include <cstddef>
#include <optional>
#include <span>

namespace grainlab::analysis {

// Needs two probe samples with distinct eps_q. `planar`: the plane's q and eps_q
// (docs/theory/two-dimensions.md), G = dq / (4 d eps_q).
double shear_modulus_from_probe(std::span<const double> deviator_stress,
                                std::span<const double> deviatoric_strain, bool planar = false);

struct SwellingLine {
    double kappa = 0.0;       // -d e / d ln p' on unloading
    double r_squared = 0.0;   // of the unloading fit
    std::size_t samples = 0;  // unloading samples fitted
};

// Nothing when fewer than two samples follow (and include) the largest p'.
std::optional<SwellingLine> swelling_line_from_unloading(std::span<const double> mean_stress,
                                                         std::span<const double> void_ratio);

}  // namespace grainlab::analysis
