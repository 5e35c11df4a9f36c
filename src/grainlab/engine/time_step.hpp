#pragma once
// Time-step estimates: the Rayleigh time of the smallest sphere for Hertz-Mindlin, and
// sqrt(m_min / k_max) for the linear law. The default step is a safety factor times the
// estimate; a larger explicit step is refused unless forced.
#include <string>
#include <vector>

#include "grainlab/contact/contact_model.hpp"
#include "grainlab/core/particles.hpp"

namespace grainlab::engine {

struct TimeStepEstimate {
    double stable = 0.0;  // the stability estimate
    std::string basis;    // how it was obtained, for the log
};

TimeStepEstimate estimate_time_step(contact::LawKind law,
                                    const std::vector<contact::Material>& materials,
                                    const ParticleStore& particles);

inline constexpr double default_time_step_safety = 0.2;

}  // namespace grainlab::engine
