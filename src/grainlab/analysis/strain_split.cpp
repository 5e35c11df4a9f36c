#include "grainlab/analysis/strain_split.hpp"

#include <stdexcept>

namespace grainlab::analysis {

StrainIncrement elastic_strain_increment(double mean_stress, double void_ratio,
                                         double mean_stress_increment,
                                         double deviator_stress_increment,
                                         const ElasticParameters& elastic) {
    if (!(mean_stress > 0.0) || !(elastic.shear_modulus > 0.0))
        throw std::invalid_argument("elastic strain: p' and G must be positive");
    StrainIncrement e;
    e.volumetric = elastic.swelling_index * mean_stress_increment /
                   ((1.0 + void_ratio) * mean_stress);                         // eq 21
    e.deviatoric = deviator_stress_increment / (3.0 * elastic.shear_modulus);  // eq 22
    return e;
}

std::vector<PathIncrement> split_path(const StressStrainPath& path,
                                      const ElasticParameters& elastic) {
    const std::size_t n = path.mean_stress.size();
    for (auto column :
         {path.deviator_stress, path.void_ratio, path.volumetric_strain, path.deviatoric_strain})
        if (column.size() != n)
            throw std::invalid_argument("stress-strain path: columns differ in length");
    if (!path.volume.empty() && path.volume.size() != n)
        throw std::invalid_argument("stress-strain path: volume column differs in length");
    const auto midpoint = [](std::span<const double> c, std::size_t i) {
        return 0.5 * (c[i - 1] + c[i]);
    };
    std::vector<PathIncrement> increments;
    for (std::size_t i = 1; i < n; ++i) {
        PathIncrement inc;
        inc.mean_stress = midpoint(path.mean_stress, i);
        inc.deviator_stress = midpoint(path.deviator_stress, i);
        inc.volume = path.volume.empty() ? 1.0 : midpoint(path.volume, i);
        inc.total.volumetric = path.volumetric_strain[i] - path.volumetric_strain[i - 1];
        inc.total.deviatoric = path.deviatoric_strain[i] - path.deviatoric_strain[i - 1];
        const StrainIncrement e = elastic_strain_increment(
            inc.mean_stress, midpoint(path.void_ratio, i),
            path.mean_stress[i] - path.mean_stress[i - 1],
            path.deviator_stress[i] - path.deviator_stress[i - 1], elastic);
        inc.plastic.volumetric = inc.total.volumetric - e.volumetric;  // eq 20
        inc.plastic.deviatoric = inc.total.deviatoric - e.deviatoric;  // eq 19
        increments.push_back(inc);
    }
    return increments;
}

}  // namespace grainlab::analysis
