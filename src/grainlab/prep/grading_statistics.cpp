#include "grainlab/prep/grading_statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "grainlab/core/errors.hpp"

namespace grainlab::prep {

double diameter_at_passing(std::span<const PassingPoint> curve, double percent) {
    const auto above = std::find_if(curve.begin(), curve.end(), [&](const PassingPoint& p) {
        return p.percent_passing >= percent;
    });
    if (above == curve.begin()) return curve.front().diameter;
    if (above == curve.end()) return curve.back().diameter;
    const PassingPoint& below = *(above - 1);
    // P is linear in ln d between the two points: ln d = ln d_a + t ln(d_b / d_a).
    const double t =
        (percent - below.percent_passing) / (above->percent_passing - below.percent_passing);
    return below.diameter * std::pow(above->diameter / below.diameter, t);
}

GradingStatistics grading_statistics(std::span<const double> diameters) {
    if (diameters.empty()) throw InputError("grading statistics need at least one diameter");
    std::vector<double> sorted(diameters.begin(), diameters.end());
    std::sort(sorted.begin(), sorted.end());
    if (!(sorted.front() > 0.0) || !std::isfinite(sorted.back()))
        throw InputError(fmt::format("diameters must be positive and finite, found {} to {} m",
                                     sorted.front(), sorted.back()));

    // Masses in units of the density times pi/6: d^3 per particle, summed per distinct size.
    struct SizeFraction {
        double diameter, mass;
    };
    std::vector<SizeFraction> steps;
    double total = 0.0;
    for (double d : sorted) {
        const double mass = d * d * d;
        if (steps.empty() || steps.back().diameter != d) steps.push_back({d, 0.0});
        steps.back().mass += mass;
        total += mass;
    }
    GradingStatistics s;
    s.count = sorted.size();
    s.solid_volume = std::numbers::pi / 6.0 * total;
    s.passing_by_mass.reserve(steps.size());
    std::vector<PassingPoint> step_middles;
    step_middles.reserve(steps.size());
    double finer = 0.0;
    for (const SizeFraction& step : steps) {
        step_middles.push_back({step.diameter, 100.0 * (finer + 0.5 * step.mass) / total});
        finer += step.mass;
        s.passing_by_mass.push_back({step.diameter, 100.0 * finer / total});
    }
    s.passing_by_mass.back().percent_passing = 100.0;  // exactly, whatever the round-off
    s.sizes = characteristic_diameters(
        [&](double percent) { return diameter_at_passing(step_middles, percent); }, sorted.front(),
        sorted.back());
    return s;
}

}  // namespace grainlab::prep
