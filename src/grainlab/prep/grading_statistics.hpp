#pragma once
// The grading of a set of spheres as a sieve analysis would report it: the passing-by-mass
// curve and its characteristic diameters d10, d30, d50, d60 with the coefficients of
// uniformity Cu = d60/d10 and curvature Cc = d30^2/(d10 d60) (docs/theory/sample-preparation.md).
#include <cstddef>
#include <span>
#include <vector>

namespace grainlab::prep {

struct PassingPoint {
    double diameter = 0.0;         // m
    double percent_passing = 0.0;  // mass of the particles of this diameter or finer, percent
};

struct CharacteristicDiameters {
    double d10 = 0.0, d30 = 0.0, d50 = 0.0, d60 = 0.0;  // m, X percent by mass finer
    double coefficient_of_uniformity = 0.0;             // Cu = d60 / d10
    double coefficient_of_curvature = 0.0;              // Cc = d30^2 / (d10 d60)
    double d_min = 0.0, d_max = 0.0;                    // m, smallest and largest diameter
    double size_ratio = 0.0;                            // d_max / d_min
};

// The diameter at which `percent` passes on a curve through `curve` (diameters increasing,
// percentages non-decreasing), linear in log d between points; the first diameter at or below
// the first point's percentage, the last above the last point's.
double diameter_at_passing(std::span<const PassingPoint> curve, double percent);

// d10, d30, d50, d60 from `diameter_at(percent)`, with Cu, Cc and the size range.
template <class DiameterAt>
CharacteristicDiameters characteristic_diameters(DiameterAt&& diameter_at, double d_min,
                                                 double d_max) {
    CharacteristicDiameters c;
    c.d10 = diameter_at(10.0);
    c.d30 = diameter_at(30.0);
    c.d50 = diameter_at(50.0);
    c.d60 = diameter_at(60.0);
    c.coefficient_of_uniformity = c.d60 / c.d10;
    c.coefficient_of_curvature = c.d30 * c.d30 / (c.d10 * c.d60);
    c.d_min = d_min;
    c.d_max = d_max;
    c.size_ratio = d_max / d_min;
    return c;
}

struct GradingStatistics {
    std::size_t count = 0;
    double solid_volume = 0.0;                  // sum of pi d^3 / 6, m^3
    std::vector<PassingPoint> passing_by_mass;  // one point per distinct diameter, ascending
    CharacteristicDiameters sizes;
};

// Statistics of drawn diameters (any order; each must be positive, and there must be one).
// dX is read off the mass passing curve, log-linear between neighbouring diameters, where
// each diameter stands at the middle of the step its own mass makes in the curve (the mass of
// the finer particles plus half its own): a finite sample's curve then neither leads nor lags
// the curve it was drawn from. Below the first step's middle dX is the smallest diameter,
// above the last one the largest, so a monodisperse set gives every dX exactly.
GradingStatistics grading_statistics(std::span<const double> diameters);

}  // namespace grainlab::prep
