#pragma once
// Runs one stage: applies what the stage sets (wall velocities and servos, cell loading),
// advances the simulation a number of steps (or, for a consolidation, until equilibrium),
// writes a row of the stage's time series at its first step, every output interval and at
// its last step (those steps are observed), and prints plain progress lines.
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "grainlab/energy/energy_ledger.hpp"
#include "grainlab/energy/stage_balance.hpp"
#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/series_row.hpp"
#include "grainlab/io/stage_series_csv.hpp"
#include "grainlab/lab/shear_micromechanics.hpp"
#include "grainlab/lab/vtk_snapshots.hpp"

namespace grainlab::lab {

struct StageProgress;  // lab/stage_progress.hpp

struct StageResult {
    std::string name;
    long long steps = 0;
    long long first_step = 0, last_step = 0;  // global step counts
    double start_time = 0.0, end_time = 0.0;  // s
    energy::EnergyLedger start_ledger;        // at the stage's first row
    engine::DampingSettings damping;          // body damping and gravity the stage ran with
    Vec3 gravity;
    energy::EnergyLedger ledger;              // at the last step (cumulative since the start)
    engine::Observation observation;          // at the last step
    std::vector<engine::WallReading> walls;   // at the last step
    std::size_t rows = 0;
    nlohmann::ordered_json results = nlohmann::ordered_json::object();  // stage-specific
};

// One row of a time series, kept in memory while the run it belongs to may be discarded.
using io::SeriesRow;

// The number of steps of a stage: `steps`, or its simulated time rounded up to whole steps.
// Throws InputError ("time: expected ...") for a time of more than 2^53 steps.
long long stage_steps(const io::Stage& stage, double time_step);

// Advances at most `max_steps` steps, observing every `interval` steps and the last one;
// `observed(sim)` is called after each observed step and returns true to stop there;
// `before_step(sim)`, when given, before every step (boundary controls). Prints a progress
// line every tenth of `max_steps`. Returns the steps taken. Starts after `steps_done` (a
// resumed stage); `after_step(k)`, when given, after every step k that does not end the loop
// (a periodic checkpoint); a signal stops it at the end of a step, after that step's row
// (Interrupted carries the steps taken).
long long advance(engine::Simulation& sim, const std::string& label, long long max_steps,
                  long long interval,
                  const std::function<bool(const engine::Simulation&)>& observed,
                  std::ostream& progress,
                  const std::function<void(engine::Simulation&)>& before_step = {},
                  long long steps_done = 0,
                  const std::function<void(long long)>& after_step = {});

// Throws NumericalError (from the engine) when the simulation blows up; the partial time
// series is left as <stage>.csv.partial. With `snapshots`, VTK snapshots are taken at the
// first step, on the observed steps the snapshots ask for and at the last step (only the
// first and last of a consolidation, whose trials may be discarded). With `micromechanics`,
// it observes every row of the present state (a shear stage's running peak).
// With `resume` (an axial test, lab/stage_progress.hpp) the stage goes on from where it was
// interrupted: its rows are written again and the test continues after its last step.
// `after_step` is called after the steps of an axial test (advance), for its checkpoints.
StageResult run_stage(engine::Simulation& sim, const io::Stage& stage, long long steps,
                      io::StageSeriesCsv& series, std::ostream& progress,
                      VtkSnapshots* snapshots = nullptr,
                      ShearMicromechanics* micromechanics = nullptr,
                      const StageProgress* resume = nullptr,
                      const std::function<void(long long)>& after_step = {});

}  // namespace grainlab::lab
