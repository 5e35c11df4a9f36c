#pragma once
// The representative-volume check of paper 002 ("DEM Simulations"): the sample is cut into
// eight layers of equal thickness along the loading axis z and the stress and void ratio of
// each layer are compared; a small spread means the sample is a representative element volume.
//
// Per layer (docs/theory/micromechanics.md, "Representative volume"):
//   stress      Love-Weber sum over the particle contacts whose contact point lies in the
//               layer, over the layer's volume: sigma_ab = (1 / V_l) sum_c f_a^c l_b^c
//               (f the force on j, l the branch vector i -> j; compression positive), so the
//               mean of the layer stresses is the sample's contact stress
//   void ratio  e = (V_l - V_s,l) / V_s,l, V_s,l the exact volume of the spheres' slices
//               between the layer's planes
// Along a periodic z the layers tile the cell (particles and contact points wrapped); between
// walls they tile the particles' extent [min(z - r), max(z + r)], each with V_l = V / 8, so
// wall contacts are not in the layer stresses (the end layers read low there).
#include <nlohmann/json.hpp>
#include <vector>

#include "grainlab/analysis/representative_volume.hpp"
#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/contact_columns.hpp"

namespace grainlab::lab {

inline constexpr std::size_t representative_layer_count = 8;

struct SampleLayer {
    double z_lo = 0.0, z_hi = 0.0;  // m
    analysis::StressTensor stress{};
    double p = 0.0, q = 0.0, void_ratio = 0.0;
};

struct LayerCheck {
    std::vector<SampleLayer> layers;
    // (max - min) / mean over the layers, of p, q and e.
    double p_spread = 0.0, q_spread = 0.0, void_ratio_spread = 0.0;
    analysis::RepresentativeVolume representative;  // c_v and max deviation of p and e

    nlohmann::ordered_json to_json() const;
};

// The present state of `sim` (its boundaries must define a volume); `contacts` of that state.
LayerCheck layer_check(const engine::Simulation& sim, const io::ContactColumns& contacts,
                       std::size_t layer_count = representative_layer_count);

}  // namespace grainlab::lab
