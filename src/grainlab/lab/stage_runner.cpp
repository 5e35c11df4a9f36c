#include "grainlab/lab/stage_runner.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>

namespace grainlab::lab {

long long stage_steps(const io::Stage& stage, double time_step) {
    if (stage.steps) return *stage.steps;
    // Round up, forgiving the round-off of a time that is a whole number of steps.
    const double n = std::ceil(*stage.duration / time_step * (1.0 - 1e-12));
    return std::max(1LL, static_cast<long long>(n));
}

double relative_energy_error(const energy::EnergyLedger& ledger) {
    const double scale = ledger.largest_term();
    return scale > 0.0 ? ledger.error() / scale : 0.0;
}

StageResult run_stage(engine::Simulation& sim, const io::Stage& stage, long long steps,
                      io::StageSeriesCsv& series, std::ostream& progress) {
    using clock = std::chrono::steady_clock;
    StageResult r;
    r.name = stage.name;
    r.steps = steps;
    r.first_step = sim.step_count();
    r.start_time = sim.time();
    for (const auto& [wall, velocity] : stage.wall_velocities)
        sim.walls()[wall].velocity = velocity;
    for (const auto& [wall, velocity] : stage.mesh_velocities) sim.meshes()[wall].velocity = velocity;
    for (const auto& [wall, servo] : stage.wall_servos) sim.walls()[wall].servo = servo;
    for (const auto& [wall, servo] : stage.cylinder_servos) sim.cylinders()[wall].servo = servo;
    for (const auto& [wall, servo] : stage.mesh_servos) sim.meshes()[wall].servo = servo;
    sim.validate_walls();  // a servo switched on here must have an area to load
    if (stage.cell) sim.set_cell_loading(*stage.cell);
    // The observation of the last observed step (or of the set-up) describes this state.
    series.write_row(sim.step_count(), sim.time(), sim.observation(), sim.ledger());

    const long long interval = stage.output_interval;
    const long long progress_stride = std::max(1LL, steps / 10);
    const auto started = clock::now();
    fmt::print(progress, "stage '{}': {} steps of {:.4g} s, a row every {} steps\n", stage.name,
               steps, sim.settings().time_step, interval);
    for (long long k = 1; k <= steps; ++k) {
        const bool row = k % interval == 0 || k == steps;
        sim.step(row);
        if (row) series.write_row(sim.step_count(), sim.time(), sim.observation(), sim.ledger());
        if (k % progress_stride == 0 || k == steps) {
            // Wall-clock figures go to the terminal only, never into the output files.
            const double elapsed = std::chrono::duration<double>(clock::now() - started).count();
            const double eta = elapsed / k * (steps - k);
            fmt::print(progress,
                       "  [{}] step {}/{} ({:.0f}%)  t = {:.6g} s  energy_error_rel = {:+.2e}  "
                       "elapsed {:.1f} s  ETA {:.1f} s\n",
                       stage.name, k, steps, 100.0 * k / steps, sim.time(),
                       relative_energy_error(sim.ledger()), elapsed, eta);
            progress.flush();
        }
    }
    r.last_step = sim.step_count();
    r.end_time = sim.time();
    r.ledger = sim.ledger();
    r.observation = sim.observation();
    r.rows = series.rows();
    return r;
}

}  // namespace grainlab::lab
