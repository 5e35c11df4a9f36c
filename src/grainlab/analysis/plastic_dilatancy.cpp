#include "grainlab/analysis/plastic_dilatancy.hpp"

#include <limits>

#include "grainlab/analysis/moving_average.hpp"

namespace grainlab::analysis {

double plastic_dilatancy(const StrainIncrement& plastic) {
    if (plastic.deviatoric == 0.0) return std::numeric_limits<double>::quiet_NaN();
    return plastic.volumetric / plastic.deviatoric;
}

std::vector<DilatancyPoint> dilatancy_series(std::span<const PathIncrement> increments,
                                             double critical_ratio,
                                             std::size_t smoothing_half_width) {
    std::vector<double> volumetric, deviatoric;
    for (const PathIncrement& inc : increments) {
        volumetric.push_back(inc.plastic.volumetric);
        deviatoric.push_back(inc.plastic.deviatoric);
    }
    volumetric = moving_average(volumetric, smoothing_half_width);
    deviatoric = moving_average(deviatoric, smoothing_half_width);
    std::vector<DilatancyPoint> points(increments.size());
    for (std::size_t i = 0; i < increments.size(); ++i) {
        DilatancyPoint& pt = points[i];
        pt.stress_ratio = increments[i].deviator_stress / increments[i].mean_stress;
        pt.dilatancy = plastic_dilatancy({volumetric[i], deviatoric[i]});
        pt.flow_rule = cam_clay_flow_rule(pt.stress_ratio, critical_ratio);
        pt.dissipation_rate = plastic_dissipation_rate(pt.dilatancy, pt.stress_ratio);
    }
    return points;
}

}  // namespace grainlab::analysis
