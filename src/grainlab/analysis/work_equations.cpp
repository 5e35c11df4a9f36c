#include "grainlab/analysis/work_equations.hpp"

#include <cmath>
#include <stdexcept>

namespace grainlab::analysis {

WorkTerms& WorkTerms::operator+=(const WorkTerms& o) {
    input += o.input;
    distortional += o.distortional;
    volumetric += o.volumetric;
    plastic += o.plastic;
    cam_clay += o.cam_clay;
    cam_clay_total_shear += o.cam_clay_total_shear;
    modified_cam_clay += o.modified_cam_clay;
    free_energy += o.free_energy;
    dissipation += o.dissipation;
    thermodynamic += o.thermodynamic;
    return *this;
}

WorkTerms& WorkTerms::operator*=(double s) {
    for (double* term :
         {&input, &distortional, &volumetric, &plastic, &cam_clay, &cam_clay_total_shear,
          &modified_cam_clay, &free_energy, &dissipation, &thermodynamic})
        *term *= s;
    return *this;
}

double consolidation_pressure(double mean_stress, double deviator_stress, double critical_ratio) {
    if (!(critical_ratio > 0.0)) throw std::invalid_argument("work equations: M must be positive");
    const double eta = deviator_stress / mean_stress;
    const double m2 = critical_ratio * critical_ratio;
    return mean_stress * (m2 + eta * eta) / m2;  // eq 26
}

WorkTerms work_increment(double mean_stress, double deviator_stress, const StrainIncrement& total,
                         const StrainIncrement& plastic, double critical_ratio) {
    const double p = mean_stress, q = deviator_stress, m = critical_ratio;
    const double pc = consolidation_pressure(p, q, m);
    const double plastic_norm = std::hypot(m * plastic.deviatoric, plastic.volumetric);
    WorkTerms w;
    w.distortional = q * total.deviatoric;                        // eq 6
    w.volumetric = p * total.volumetric;                          // eq 7
    w.input = w.distortional + w.volumetric;                      // eq 15
    w.plastic = q * plastic.deviatoric + p * plastic.volumetric;  // eq 16
    w.cam_clay = m * p * plastic.deviatoric;                      // eq 17
    w.cam_clay_total_shear = m * p * total.deviatoric;
    w.modified_cam_clay = p * plastic_norm;           // eq 18
    w.free_energy = 0.5 * pc * plastic.volumetric;    // eq 23
    w.dissipation = 0.5 * pc * plastic_norm;          // eq 24
    w.thermodynamic = w.free_energy + w.dissipation;  // eq 25
    return w;
}

std::vector<WorkTerms> cumulative_work(std::span<const PathIncrement> increments,
                                       double critical_ratio) {
    std::vector<WorkTerms> totals(increments.size() + 1);
    for (std::size_t i = 0; i < increments.size(); ++i) {
        const PathIncrement& inc = increments[i];
        WorkTerms w = work_increment(inc.mean_stress, inc.deviator_stress, inc.total, inc.plastic,
                                     critical_ratio);
        w *= inc.volume;  // eqs 12-14
        totals[i + 1] = totals[i];
        totals[i + 1] += w;
    }
    return totals;
}

}  // namespace grainlab::analysis
