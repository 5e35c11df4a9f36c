#include "grainlab/analysis/representative_volume.hpp"

#include <stdexcept>

#include "grainlab/analysis/sample_statistics.hpp"

namespace grainlab::analysis {

namespace {
LayerSpread spread(std::span<const double> values) {
    return {coefficient_of_variation(values), max_relative_deviation(values)};
}
}  // namespace

RepresentativeVolume representative_volume(std::span<const double> layer_stress,
                                           std::span<const double> layer_void_ratio) {
    if (layer_stress.size() != layer_void_ratio.size() || layer_stress.empty())
        throw std::invalid_argument(
            "representative volume: one stress and one void ratio per layer");
    return {spread(layer_stress), spread(layer_void_ratio)};
}

}  // namespace grainlab::analysis
