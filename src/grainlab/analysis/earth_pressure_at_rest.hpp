#pragma once
// Coefficient of earth pressure at rest from a one-dimensional (oedometer) compression test
// (paper 003, chapter 5):
//
//     K0 = sigma_h / sigma_v                     (paper 003, eq 5.4)
//
// averaged over the loading branch (samples up to the largest sigma_v, before any unloading)
// within a vertical-stress range, as paper 003 averages K0 over the linear region (Table 5.2).
// Jaky's relation K0 = 1 - sin phi (paper 003, eq 2.4) then gives the friction angle
// phi_K0 = asin(1 - K0).
#include <cstddef>
#include <limits>
#include <optional>
#include <span>

namespace grainlab::analysis {

struct VerticalStressRange {
    double min = 0.0;                                      // Pa; skip seating below it
    double max = std::numeric_limits<double>::infinity();  // Pa
};

struct EarthPressureAtRest {
    double k0 = 0.0;
    double friction_angle = 0.0;  // Jaky's phi_K0, radians
    std::size_t samples = 0;      // loading samples averaged
};

// Nothing when no loading sample with sigma_v > 0 falls in the range.
std::optional<EarthPressureAtRest> earth_pressure_at_rest(std::span<const double> vertical_stress,
                                                          std::span<const double> horizontal_stress,
                                                          const VerticalStressRange& range);

}  // namespace grainlab::analysis
