#pragma once
// Static equilibrium of a sample under an isotropic target stress p0, by the criteria users
// of PFC and YADE apply (paper 002 prepares its samples to such a state): the mean stress
// within a tolerance of p0, the principal stresses within a tolerance of each other, the
// unbalanced force ratio small, and the kinetic energy of the particles that carry load
// (two contacts or more, as Zm counts them) small against the strain energy.
#include <algorithm>
#include <cmath>
#include <limits>

#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"

namespace grainlab::lab {

struct EquilibriumState {
    double stress_error = std::numeric_limits<double>::infinity();  // |p - p0| / p0
    double anisotropy = std::numeric_limits<double>::infinity();    // max_a |s_aa - p| / p
    double unbalanced_force_ratio = std::numeric_limits<double>::infinity();
    // Kinetic energy of the mechanically active particles over the strain energy.
    double kinetic_ratio = std::numeric_limits<double>::infinity();

    bool meets(const io::EquilibriumCriteria& c) const {
        return stress_error <= c.stress_tolerance && anisotropy <= c.isotropy_tolerance &&
               unbalanced_force_ratio <= c.unbalanced_force_ratio && kinetic_ratio <= c.kinetic_ratio;
    }
};

// The normal stresses are those of the Love-Weber tensor (compression positive); the sample
// needs boundaries that define its volume. In a cylinder (`axisymmetric`) the radial wall
// holds only the mean radial stress, so the isotropy compares (sxx + syy)/2 and szz.
inline EquilibriumState equilibrium_state(const engine::Observation& o,
                                          const energy::EnergyLedger& ledger, double target,
                                          bool axisymmetric = false) {
    EquilibriumState s;
    if (!o.has_stress) return s;
    const double p = (o.stress[0] + o.stress[4] + o.stress[8]) / 3.0;
    s.stress_error = std::abs(p / target - 1.0);
    s.anisotropy = 0.0;
    const double radial = 0.5 * (o.stress[0] + o.stress[4]);
    const double normal[3] = {axisymmetric ? radial : o.stress[0],
                              axisymmetric ? radial : o.stress[4], o.stress[8]};
    for (double sigma : normal)
        s.anisotropy = p > 0.0 ? std::max(s.anisotropy, std::abs(sigma / p - 1.0))
                               : std::numeric_limits<double>::infinity();
    s.unbalanced_force_ratio = o.unbalanced_force_ratio;
    const double strain = ledger.E_strain_n + ledger.E_strain_t;
    s.kinetic_ratio = strain > 0.0 ? o.kinetic_energy_mechanical / strain : std::numeric_limits<double>::infinity();
    return s;
}

}  // namespace grainlab::lab
