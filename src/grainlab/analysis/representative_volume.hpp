#pragma once
// Representative-volume check (paper 002, "DEM Simulations"): the sample is cut into layers
// along the loading axis (paper 002 uses eighths of the cell length) and the mean stress and
// void ratio of each layer are compared. A small spread among layers means the sample is a
// representative element volume and its averages are meaningful.
//
// Spread of each quantity: the coefficient of variation (population standard deviation /
// mean) and the largest relative deviation of one layer from the mean, max |x_i - x| / x.
#include <span>

namespace grainlab::analysis {

struct LayerSpread {
    double coefficient_of_variation = 0.0;
    double max_relative_deviation = 0.0;
};

struct RepresentativeVolume {
    LayerSpread stress;
    LayerSpread void_ratio;

    // Whether every layer lies within `tolerance` (relative) of the mean, for both quantities.
    bool within(double tolerance) const {
        return stress.max_relative_deviation <= tolerance &&
               void_ratio.max_relative_deviation <= tolerance;
    }
};

// One value per layer in each span, same number of layers (at least one).
RepresentativeVolume representative_volume(std::span<const double> layer_stress,
                                           std::span<const double> layer_void_ratio);

}  // namespace grainlab::analysis
