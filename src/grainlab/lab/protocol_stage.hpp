#pragma once
// The laboratory protocols a stage can run (io::Protocol): axial tests (drained and
// undrained triaxial, oedometer, shear probe) driven until a stop criterion, and isotropic
// loading paths (loading and unloading to given mean stresses, the isotropic probe) taken
// from equilibrium to equilibrium. Each returns what the summary reports of it.
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/stage_progress.hpp"
#include "grainlab/lab/stage_runner.hpp"

namespace grainlab::lab {

using RowWriter = std::function<void(const SeriesRow&)>;

// At most `max_steps`; stops at the first of stage.stop's criteria (reported as
// "stopped_by"). Undrained tests also report the excess pore pressure a drained total
// stress path implies, u = p0 + q/3 - p'.
// With `resume`, goes on from an interrupted test's progress (its rows already written, the
// state restored to its last step). `after_step(k)` after its steps (lab/stage_runner.hpp,
// advance).
nlohmann::ordered_json run_axial_test(engine::Simulation& sim, const io::Stage& stage,
                                      long long max_steps, const RowWriter& write,
                                      std::ostream& progress,
                                      const StageProgress* resume = nullptr,
                                      const std::function<void(long long)>& after_step = {});

// Each pressure in turn (the isotropic probe: p (1 + amplitude), then back to p), to
// equilibrium, each taking at most `max_steps`.
nlohmann::ordered_json run_isotropic_test(engine::Simulation& sim, const io::Stage& stage,
                                          long long max_steps, const RowWriter& write,
                                          std::ostream& progress);

}  // namespace grainlab::lab
