#pragma once
// A pluviation's results at a stage's end (summary.json): the deposit's density in the mold as
// paper 003 measures it (analysis/deposit_density.hpp).
//
//   deposit_solids_fraction   D, the mean density up to the centres of the particles above the
//                             deposit's centre (Table 4.1's "% solids" / 100)
//   deposit_void_ratio        (1 - D) / D
//   deposit_particles         particles in the mold
//   deposit_median_height_m   the deposit's centre above the mold's floor
#include <nlohmann/json.hpp>

#include "grainlab/analysis/deposit_density.hpp"
#include "grainlab/prep/pluviation_apparatus.hpp"

namespace grainlab::lab {

inline nlohmann::ordered_json deposit_results(const ParticleStore& p,
                                              const prep::PluviationApparatus& apparatus) {
    nlohmann::ordered_json results = nlohmann::ordered_json::object();
    const analysis::MoldSection mold{0.0, 0.0, apparatus.mold_width, apparatus.mold_height};
    const auto d = analysis::deposit_density(p, mold, apparatus.density_heights);
    if (!d) return results;
    results["deposit_solids_fraction"] = d->solids_fraction;
    results["deposit_void_ratio"] = (1.0 - d->solids_fraction) / d->solids_fraction;
    results["deposit_particles"] = d->particles;
    results["deposit_median_height_m"] = d->median_height;
    return results;
}

}  // namespace grainlab::lab
