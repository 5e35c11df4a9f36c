#include "grainlab/engine/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace grainlab::engine {

TimeStepEstimate estimate_time_step(contact::LawKind law,
                                    const std::vector<contact::Material>& materials,
                                    const ParticleStore& particles) {
    double estimate = std::numeric_limits<double>::infinity();
    if (law == contact::LawKind::hertz_mindlin) {
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const contact::Material& m = materials[particles.material[i]];
            estimate = std::min(estimate, contact::rayleigh_time(particles.radius[i], m.density,
                                                                 m.shear_modulus, m.poisson_ratio));
        }
        return {estimate, fmt::format("Rayleigh time of the smallest sphere, {:.4g} s", estimate)};
    }
    double stiffest = 0.0;
    for (const auto& a : materials)
        for (const auto& b : materials)
            stiffest = std::max(stiffest, contact::LinearLaw::pair(a, b).normal_stiffness);
    double lightest = particles.size() ? std::numeric_limits<double>::infinity() : 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) lightest = std::min(lightest, particles.mass(i));
    estimate = std::sqrt(lightest / stiffest);
    return {estimate, fmt::format("sqrt(m_min / kn_max) = {:.4g} s", estimate)};
}

}  // namespace grainlab::engine
