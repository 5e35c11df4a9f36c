#pragma once
// Paper 003's smoothing of boundary data (section 5.1: "each value on the graphs is the average
// of the values from the 50 previous timesteps and the next 50 timesteps"; section 6.1: 500): with
// [output] boundary_smoothing = W, a stage also writes OUTDIR/<stage>_smoothed.csv, one row per row
// of <stage>.csv, holding for each wall the mean over the steps k - W .. k + W of the stage (fewer
// at its ends, the window cut to the stage's steps) of the force it exerts on the particles and of
// its stress:
//
//   step,time,steps_averaged,wall_<name>_fx,_fy,_fz,_stress,...
//
// It is written for generic stages and the axial protocols, the stages that run step by step
// (a consolidation's or an isotropic test's equilibria may be tried again from a saved state);
// a stage resumed from a mid-stage checkpoint does not have the steps before it and writes
// none. The file is written as NAME.partial and renamed when the stage ends (io/atomic_file).
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/io/series_row.hpp"

namespace grainlab::lab {

// A generic stage (neither a consolidation nor a growth to a target) or an axial protocol.
inline bool runs_step_by_step(const io::Stage& stage) {
    if (stage.consolidate) return false;
    if (stage.loading)
        return stage.protocol != io::Protocol::isotropic &&
               stage.protocol != io::Protocol::isotropic_probe;
    return !(stage.grow && stage.grow->target != io::Growth::Target::factor);
}

class SmoothedWallSeries {
  public:
    SmoothedWallSeries(const std::filesystem::path& path, const engine::Simulation& sim,
                       long long half_width);

    // The walls after a step (or at the stage's start): to be called once per step.
    void record(const engine::Simulation& sim);
    // The rows of the stage's series written so far: each one's smoothed row is written once
    // the window after it has been recorded.
    void mark_rows(const std::vector<io::SeriesRow>& rows);
    // The rows left, their windows cut at the stage's end; renames the file.
    void finish(const engine::Simulation& sim, const std::vector<io::SeriesRow>& rows);

  private:
    void write_ready(bool all);

    io::AtomicFile file_;
    long long half_width_ = 0;
    std::size_t walls_ = 0;
    // The last 2 W + 1 steps recorded, a ring: slot k holds a step and, per wall, fx, fy, fz
    // and the stress (no allocation in the step loop).
    std::size_t capacity_ = 0, recorded_ = 0;  // slots, steps recorded so far
    std::vector<long long> steps_;
    std::vector<double> values_;
    std::vector<double> sum_;  // scratch of a row's means
    std::vector<engine::WallReading> readings_;  // scratch of a step's readings
    struct Row {
        long long step = 0;
        double time = 0.0;
    };
    std::deque<Row> pending_;  // rows not written yet
    std::size_t marked_ = 0;   // rows of the series seen
};

}  // namespace grainlab::lab
