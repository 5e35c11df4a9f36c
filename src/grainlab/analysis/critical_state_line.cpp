#include "grainlab/analysis/critical_state_line.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "grainlab/analysis/linear_fit.hpp"

namespace grainlab::analysis {

double CriticalStateLine::void_ratio(double mean_stress) const {
    return gamma - lambda * std::log(mean_stress / reference_pressure);
}

double CriticalStateLine::state_parameter(double e, double mean_stress) const {
    return e - void_ratio(mean_stress);
}

CriticalStateLine fit_critical_state_line(std::span<const double> mean_stress,
                                          std::span<const double> deviator_stress,
                                          std::span<const double> void_ratio,
                                          double reference_pressure) {
    if (deviator_stress.size() != mean_stress.size() || void_ratio.size() != mean_stress.size())
        throw std::invalid_argument("critical-state fit: p', q and e differ in length");
    if (!(reference_pressure > 0.0))
        throw std::invalid_argument("critical-state fit: reference pressure must be positive");
    std::vector<double> log_p;
    for (double p : mean_stress) {
        if (!(p > 0.0)) throw std::invalid_argument("critical-state fit: p' must be positive");
        log_p.push_back(std::log(p / reference_pressure));
    }
    CriticalStateLine line;
    line.reference_pressure = reference_pressure;
    line.critical_ratio = fit_slope_through_origin(mean_stress, deviator_stress);
    const LineFit e_fit = fit_line(log_p, void_ratio);
    line.gamma = e_fit.intercept;
    line.lambda = -e_fit.slope;
    line.r_squared_void_ratio = e_fit.r_squared;
    return line;
}

}  // namespace grainlab::analysis
