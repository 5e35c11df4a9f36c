#pragma once
// Static equilibrium of a sample under an isotropic target stress p0, by the criteria users
// of PFC and YADE apply (paper 002 prepares its samples to such a state): the mean stress
// within a tolerance of p0, the principal stresses within a tolerance of each other, the
// unbalanced force ratio small, and the kinetic energy of the particles that carry load
// (two contacts or more, as Zm counts them) small against the strain energy.
#include <algorithm>
#include <cmath>
#include <limits>

#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"

namespace grainlab::lab {

struct EquilibriumState {
    double stress_error = std::numeric_limits<double>::infinity();  // |p - p0| / p0
    double anisotropy = std::numeric_limits<double>::infinity();    // IsotropyMeasure
    double unbalanced_force_ratio = std::numeric_limits<double>::infinity();
    // Kinetic energy of the mechanically active particles over the strain energy.
    double kinetic_ratio = std::numeric_limits<double>::infinity();

    bool meets(const io::EquilibriumCriteria& c) const {
        return stress_error <= c.stress_tolerance && anisotropy <= c.isotropy_tolerance &&
               unbalanced_force_ratio <= c.unbalanced_force_ratio && kinetic_ratio <= c.kinetic_ratio;
    }
};

// How far from isotropic a state is, by what its boundaries can control:
//  - full_tensor: q / p of the whole Love-Weber tensor, shear stresses included (paper 002
//    eq 11): the periodic cell servoes its shear as well as its normal stresses;
//  - normal_stresses: max_a |s_aa / p - 1| along the walls' axes. Rigid plane walls cannot
//    relax a shear stress (an uneven traction along a frictionless wall holds one), so a
//    box of servo walls is judged on the stresses its servos control;
//  - axisymmetric: a cylinder's radial wall holds only the mean radial stress, so the
//    measure compares (sxx + syy)/2 and szz.
enum class IsotropyMeasure { full_tensor, normal_stresses, axisymmetric };

// The stresses are those of the Love-Weber tensor (compression positive); the sample needs
// boundaries that define its volume.
inline EquilibriumState equilibrium_state(const engine::Observation& o,
                                          const energy::EnergyLedger& ledger, double target,
                                          IsotropyMeasure measure) {
    EquilibriumState s;
    if (!o.has_stress) return s;
    const double p = analysis::mean_stress(o.stress, o.planar);
    s.stress_error = std::abs(p / target - 1.0);
    s.anisotropy = std::numeric_limits<double>::infinity();
    if (p > 0.0 && measure == IsotropyMeasure::full_tensor)
        s.anisotropy = analysis::deviator_stress(o.stress, o.planar) / p;
    if (p > 0.0 && measure != IsotropyMeasure::full_tensor) {
        const bool axisymmetric = measure == IsotropyMeasure::axisymmetric;
        const double radial = 0.5 * (o.stress[0] + o.stress[4]);
        const double normal[3] = {axisymmetric ? radial : o.stress[0],
                                  axisymmetric ? radial : o.stress[4], o.stress[8]};
        s.anisotropy = 0.0;
        for (int a = 0; a < (o.planar ? 2 : 3); ++a)  // 2D: the plane's two
            s.anisotropy = std::max(s.anisotropy, std::abs(normal[a] / p - 1.0));
    }
    s.unbalanced_force_ratio = o.unbalanced_force_ratio;
    const double strain = ledger.E_strain_n + ledger.E_strain_t;
    s.kinetic_ratio = strain > 0.0 ? o.kinetic_energy_mechanical / strain : std::numeric_limits<double>::infinity();
    return s;
}

}  // namespace grainlab::lab
