#include "grainlab/analysis/steady_state.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "grainlab/analysis/friction_angles.hpp"
#include "grainlab/analysis/linear_fit.hpp"
#include "grainlab/analysis/sample_statistics.hpp"

namespace grainlab::analysis {

namespace {
std::size_t window_start(const TriaxialSeries& series, double width) {
    const double end = series.axial_strain.back();
    std::size_t first = series.size() - 1;
    while (first > 0 && series.axial_strain[first - 1] >= end - width) --first;
    return first;
}
}  // namespace

SteadyStateCheck check_steady_state(const TriaxialSeries& series,
                                    const SteadyStateCriteria& criteria) {
    series.require(series.volumetric_strain, "volumetric_strain");
    series.require(series.q, "q");
    series.require(series.p, "p");
    SteadyStateCheck check;
    const std::size_t n = series.size();
    const double span_covered = series.axial_strain.back() - series.axial_strain.front();
    check.first_index = window_start(series, criteria.window_axial_strain);
    check.samples = n - check.first_index;
    const auto axial = series.axial_strain.subspan(check.first_index);
    if (check.samples < 2 || axial.front() == axial.back()) return check;
    std::vector<double> eta(check.samples);
    for (std::size_t k = 0; k < check.samples; ++k) {
        const double p = series.p[check.first_index + k];
        if (!(p > 0.0)) throw std::invalid_argument("steady state: p' must be positive");
        eta[k] = series.q[check.first_index + k] / p;
    }
    check.stress_ratio = mean(eta);
    check.stress_ratio_change = fit_line(axial, eta).slope * criteria.window_axial_strain;
    check.dilatancy_rate =
        fit_line(axial, series.volumetric_strain.subspan(check.first_index)).slope;
    check.reached = span_covered >= criteria.window_axial_strain &&
                    std::abs(check.stress_ratio_change) <= criteria.max_stress_ratio_change &&
                    std::abs(check.dilatancy_rate) <= criteria.max_dilatancy_rate;
    return check;
}

std::optional<CriticalState> critical_state_at_end(const TriaxialSeries& series,
                                                   const SteadyStateCriteria& criteria) {
    const SteadyStateCheck check = check_steady_state(series, criteria);
    if (!check.reached) return std::nullopt;
    CriticalState cs;
    cs.stress_ratio = check.stress_ratio;
    cs.friction_angle = series.planar  // sin = M / 2 in the plane, else 3M / (6 + M)
                            ? friction_angle_from_planar_stress_ratio(cs.stress_ratio)
                            : friction_angle_from_stress_ratio(cs.stress_ratio);
    cs.mean_stress = mean(series.p.subspan(check.first_index));
    cs.deviator_stress = mean(series.q.subspan(check.first_index));
    return cs;
}

}  // namespace grainlab::analysis
