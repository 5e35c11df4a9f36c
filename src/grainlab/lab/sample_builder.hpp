#pragma once
// Turns a Scenario into a ready Simulation: builds the particles (from the CSV, checked for
// overlaps, or as a random gas), chooses the time step and assembles the engine.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "grainlab/core/particles.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"

namespace grainlab::lab {

struct TimeStepChoice {
    double value = 0.0;     // the step used, s
    double estimate = 0.0;  // the stability estimate, s
    double safety = 0.0;    // the factor applied when "auto"
    std::string basis;      // how the estimate was obtained
    std::string mode;       // "auto", "explicit" or "forced" (explicit above the estimate)
};

struct PreparedRun {
    std::unique_ptr<engine::Simulation> simulation;
    TimeStepChoice time_step;
    nlohmann::ordered_json sample;  // particle count and grading statistics (d10 ... Cu, Cc)
};

// Throws InputError naming the scenario file and key path (or the CSV line).
ParticleStore build_particles(const io::Scenario& scenario);
TimeStepChoice choose_time_step(const io::Scenario& scenario, const ParticleStore& particles);
PreparedRun prepare_run(const io::Scenario& scenario);

// The generated sample's statistics: count, solid volume, and d10, d30, d50, d60, Cu, Cc
// and the size range by mass, with the requested ones when a grading was given.
nlohmann::ordered_json sample_report(const io::Scenario& scenario, const ParticleStore& particles);

}  // namespace grainlab::lab
