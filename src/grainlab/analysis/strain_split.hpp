#pragma once
// Elastic/plastic split of triaxial strain increments (paper 002, eqs 19-22):
//
//     d eps_q = d eps_q^e + d eps_q^p                  (19)
//     d eps_v = d eps_v^e + d eps_v^p                  (20)
//     d eps_v^e = d p' / K = kappa d p' / ((1 + e) p')  (21)
//     d eps_q^e = d q / (3 G)                          (22)
//
// with a constant shear modulus G and the swelling index kappa (elastic_moduli.hpp). Strains
// compression positive; eps_q = 2/3 (eps_z - (eps_x + eps_y)/2) (eq 8) and
// eps_v = eps_x + eps_y + eps_z (eq 9 prints a factor 1/3 that would make eq 15 fail; the
// sum is the volumetric strain work-conjugate to p').
#include <cstddef>
#include <span>
#include <vector>

namespace grainlab::analysis {

struct StrainIncrement {
    double volumetric = 0.0;  // d eps_v
    double deviatoric = 0.0;  // d eps_q
};

struct ElasticParameters {
    double shear_modulus = 0.0;   // G, Pa
    double swelling_index = 0.0;  // kappa
};

// Eqs 21-22 at mean stress p' and void ratio e, for stress increments d p' and d q.
StrainIncrement elastic_strain_increment(double mean_stress, double void_ratio,
                                         double mean_stress_increment,
                                         double deviator_stress_increment,
                                         const ElasticParameters& elastic);

// A sampled stress-strain path: cumulative values at each sample. `volume` (m^3) is optional:
// empty means work per unit volume.
struct StressStrainPath {
    std::span<const double> mean_stress;        // p'
    std::span<const double> deviator_stress;    // q
    std::span<const double> void_ratio;         // e
    std::span<const double> volumetric_strain;  // eps_v
    std::span<const double> deviatoric_strain;  // eps_q
    std::span<const double> volume;             // V, or empty
};

// One increment of the path, between samples beta - 1 and beta: stresses, void ratio and
// volume at the midpoint (second order in the increment), total and plastic strain increments.
struct PathIncrement {
    double mean_stress = 0.0;
    double deviator_stress = 0.0;
    double volume = 1.0;
    StrainIncrement total;
    StrainIncrement plastic;
};

// The n - 1 increments of an n-sample path, split by eqs 19-22.
std::vector<PathIncrement> split_path(const StressStrainPath& path,
                                      const ElasticParameters& elastic);

}  // namespace grainlab::analysis
