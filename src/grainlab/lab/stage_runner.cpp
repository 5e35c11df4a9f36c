#include "grainlab/lab/stage_runner.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>

#include "grainlab/core/errors.hpp"
#include "grainlab/lab/automatic_speeds.hpp"
#include "grainlab/lab/consolidation.hpp"
#include "grainlab/lab/growth_stage.hpp"
#include "grainlab/lab/interruption.hpp"
#include "grainlab/lab/progress_line.hpp"
#include "grainlab/lab/protocol_stage.hpp"
#include "grainlab/lab/stage_progress.hpp"
#include "grainlab/prep/particle_selection.hpp"

namespace grainlab::lab {

long long stage_steps(const io::Stage& stage, double time_step) {
    if (stage.steps) return *stage.steps;
    // Round up, forgiving the round-off of a time that is a whole number of steps.
    const double n = std::ceil(*stage.duration / time_step * (1.0 - 1e-12));
    // Above 2^53 a double no longer counts steps one by one (and a long long overflows a
    // little later): the stage would not run the time asked.
    constexpr double countable = 9007199254740992.0;  // 2^53
    if (!(n <= countable))
        throw InputError(fmt::format(
            "time: expected a time of at most 2^53 steps ({:.6g} s at the time step {:.6g} s), "
            "found {:.6g} s, {:.3g} steps",
            countable * time_step, time_step, *stage.duration, n));
    return std::max(1LL, static_cast<long long>(n));
}

long long advance(engine::Simulation& sim, const std::string& label, long long max_steps,
                  long long interval,
                  const std::function<bool(const engine::Simulation&)>& observed,
                  std::ostream& progress,
                  const std::function<void(engine::Simulation&)>& before_step, long long steps_done,
                  const std::function<void(long long)>& after_step) {
    ProgressLine line(progress, label, max_steps);
    for (long long k = steps_done + 1; k <= max_steps; ++k) {
        const bool row = k % interval == 0 || k == max_steps;
        if (before_step) before_step(sim);
        sim.step(row);
        const bool stop = row && observed(sim);
        line.update(k, sim, stop || k == max_steps);
        if (stop) return k;
        if (after_step) after_step(k);
        stop_if_interrupted(k);  // at the end of a whole step, its row written
    }
    return max_steps;
}

namespace {

// What the stage sets before it runs: wall velocities and servos, damping and gravity,
// removal (returns the particles removed), growth, the cell loading of a generic stage.
std::size_t set_up_stage(engine::Simulation& sim, const io::Stage& stage, std::ostream& progress) {
    for (const auto& [wall, velocity] : stage.wall_velocities)
        sim.walls()[wall].velocity = velocity;
    for (const auto& [wall, velocity] : stage.mesh_velocities)
        sim.meshes()[wall].velocity = velocity;
    for (const auto& [wall, servo] : stage.wall_servos) sim.walls()[wall].servo = servo;
    for (const auto& [wall, servo] : stage.cylinder_servos) sim.cylinders()[wall].servo = servo;
    for (const auto& [wall, servo] : stage.mesh_servos) sim.meshes()[wall].servo = servo;
    for (const std::size_t wall : stage.added_meshes) {
        sim.add_mesh_wall(wall);
        fmt::print(progress, "stage '{}': added wall '{}'\n", stage.name, sim.meshes()[wall].name);
    }
    for (const std::size_t wall : stage.removed_meshes) {
        sim.remove_mesh_wall(wall);
        fmt::print(progress, "stage '{}': removed wall '{}'\n", stage.name,
                   sim.meshes()[wall].name);
    }
    sim.validate_walls();  // a servo switched on here must have an area to load
    set_automatic_servo_speeds(sim, default_consolidation_inertia_number);
    sim.set_damping(stage.damping);
    sim.set_gravity(stage.gravity);
    std::size_t removed = 0;
    if (stage.remove) {
        const io::Removal& r = *stage.remove;
        const std::size_t count =
            r.count.value_or(prep::selection_count(sim.particles().size(), r.fraction));
        if (count > sim.particles().size())
            throw InputError(fmt::format(
                "stage '{}': remove.count: expected at most the {} particles of the sample, "
                "found {}",
                stage.name, sim.particles().size(), count));
        const auto ids =
            r.outside
                ? prep::particle_ids_outside(sim.particles(), r.outside->first, r.outside->second)
            : r.smallest ? prep::smallest_particle_ids(sim.particles(), count)
                         : prep::random_particle_ids(sim.particles(), count, r.seed);
        sim.remove_particles(ids);
        removed = ids.size();
        fmt::print(progress, "stage '{}': removed {} particles ({})\n", stage.name, ids.size(),
                   r.outside    ? "outside the region"
                   : r.smallest ? "the smallest"
                                : "at random");
    }
    // A growth to a target is the stage's own run (lab/growth_stage.hpp).
    if (stage.grow && stage.grow->target == io::Growth::Target::factor)
        sim.set_growth_factor(stage.grow->factor, stage.grow->rate);
    // A consolidation or a protocol sets the cell's axes itself (with these rates).
    if (stage.cell && stage.protocol == io::Protocol::generic) {
        boundary::CellLoading loading = *stage.cell;
        // "auto" follows the largest stress target (the reader refuses a stage without one).
        double pressure = 0.0;
        for (const auto& a : loading.axes)
            if (a.mode == boundary::AxisControl::stress)
                pressure = std::max(pressure, a.target_stress);
        set_automatic_strain_rate(sim, loading, pressure, default_consolidation_inertia_number);
        sim.set_cell_loading(loading);
    }
    return removed;
}

// How far the radii are from their targets, the largest 1 - r / r_target.
double growth_shortfall(const engine::Simulation& sim) {
    const ParticleStore& p = sim.particles();
    double shortfall = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        shortfall = std::max(shortfall, 1.0 - p.radius[i] / sim.growth().target_radius(p.id[i]));
    return shortfall;
}

}  // namespace

StageResult run_stage(engine::Simulation& sim, const io::Stage& stage, long long steps,
                      io::StageSeriesCsv& series, std::ostream& progress, VtkSnapshots* snapshots,
                      ShearMicromechanics* micromechanics, const StageProgress* resume,
                      const std::function<void(long long)>& after_step) {
    StageResult r;
    r.name = stage.name;
    // A resumed test's state already holds what the stage set up; its rows are written again.
    r.first_step = resume ? resume->rows.front().step : sim.step_count();
    r.start_time = resume ? resume->rows.front().time : sim.time();
    const std::size_t removed = resume ? 0 : set_up_stage(sim, stage, progress);
    if (resume)
        for (const SeriesRow& row : resume->rows) series.write_row(row);

    auto write = [&](const SeriesRow& row) {
        series.write_row(row);
        if (micromechanics && row.step == sim.step_count()) micromechanics->observe(sim);
        // Rows of the present state (not of a buffered trial) may carry a snapshot.
        if (snapshots && row.step == sim.step_count() && row.step != r.first_step)
            snapshots->at_observed_step(sim);
    };
    const long long interval = stage.output_interval;
    if (snapshots && !resume) snapshots->take(sim);
    if (stage.consolidate) {
        fmt::print(progress,
                   "stage '{}': consolidation to {:.6g} Pa, at most {} steps per "
                   "equilibrium, checked every {} steps\n",
                   stage.name, stage.consolidate->pressure, steps, interval);
        ConsolidationRun c = consolidate(sim, stage, steps, progress);
        for (const auto& row : c.rows) write(row);
        r.results = std::move(c.report);
    } else if (stage.loading) {
        fmt::print(progress, "stage '{}': {} test, at most {} steps{}, a row every {} steps\n",
                   stage.name, io::protocol_name(stage.protocol), steps,
                   stage.protocol == io::Protocol::isotropic ||
                           stage.protocol == io::Protocol::isotropic_probe
                       ? " per equilibrium"
                       : "",
                   interval);
        const bool isotropic = stage.protocol == io::Protocol::isotropic ||
                               stage.protocol == io::Protocol::isotropic_probe;
        r.results = isotropic
                        ? run_isotropic_test(sim, stage, steps, write, progress)
                        : run_axial_test(sim, stage, steps, write, progress, resume, after_step);
    } else if (stage.grow && stage.grow->target != io::Growth::Target::factor) {
        r.results["growth"] = grow_to_target(sim, stage, steps, write, progress);
    } else {
        // The observation of the last observed step (or of the set-up) describes this state.
        write(SeriesRow::of(sim));
        fmt::print(progress, "stage '{}': {} steps of {:.4g} s, a row every {} steps\n", stage.name,
                   steps, sim.settings().time_step, interval);
        advance(
            sim, stage.name, steps, interval,
            [&](const engine::Simulation& s) {
                write(SeriesRow::of(s));
                return false;
            },
            progress, {}, 0, after_step);
    }
    if (snapshots) snapshots->take(sim);
    if (stage.remove) r.results["removed_particles"] = removed;
    if (stage.grow) r.results["growth_complete"] = !sim.growing();
    if (stage.grow && sim.growing()) r.results["growth_shortfall"] = growth_shortfall(sim);
    r.steps = sim.step_count() - r.first_step;
    r.last_step = sim.step_count();
    r.end_time = sim.time();
    r.ledger = sim.ledger();
    r.start_ledger = series.rows() ? series.written().front().ledger : r.ledger;
    r.damping = sim.settings().damping;
    r.gravity = sim.settings().gravity;
    r.observation = sim.observation();
    r.walls = sim.wall_readings();
    r.rows = series.rows();
    return r;
}

}  // namespace grainlab::lab
