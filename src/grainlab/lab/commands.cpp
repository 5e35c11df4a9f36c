#include "grainlab/lab/commands.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <optional>

#include "grainlab/analysis/inertia_number.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/io/particle_csv_writer.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/run_summary.hpp"
#include "grainlab/lab/sample_builder.hpp"
#include "grainlab/lab/stage_results.hpp"
#include "grainlab/lab/stage_runner.hpp"
#include "grainlab/lab/vtk_snapshots.hpp"

namespace grainlab::lab {
namespace {

void describe_time_step(std::ostream& log, const TimeStepChoice& dt) {
    if (dt.mode == "auto")
        fmt::print(log,
                   "time step {:.6g} s = safety factor {} x stability estimate {:.6g} s ({})\n",
                   dt.value, dt.safety, dt.estimate, dt.basis);
    else
        fmt::print(log, "time step {:.6g} s, {}{}; stability estimate {:.6g} s ({})\n", dt.value,
                   dt.mode == "forced"     ? "forced above the estimate"
                   : dt.mode == "explicit" ? "set explicitly"
                                           : dt.mode,
                   dt.mode == "forced" ? " (results may be unstable)" : "", dt.estimate, dt.basis);
}

// Runs `body`, mapping the two failure kinds (and anything unexpected) to exit statuses.
template <class Body, class OnFailure>
int guarded(std::ostream& log, Body&& body, OnFailure&& on_failure) {
    std::string message;
    int status = 0;
    try {
        return body();
    } catch (const InputError& e) {
        message = e.what();
        status = exit_input_error;
    } catch (const NumericalError& e) {
        message = fmt::format("numerical failure: {}", e.what());
        status = exit_numerical_error;
    } catch (const std::exception& e) {
        message = e.what();
        status = 1;
    }
    fmt::print(log, "grainlab: error: {}\n", message);
    on_failure(message, status);
    return status;
}

// Once per stage: a loading faster than quasi-static makes the results rate-dependent.
void warn_if_not_quasi_static(std::ostream& log, const std::string& stage, double inertia_number) {
    if (inertia_number > analysis::quasi_static_inertia_number)
        fmt::print(log,
                   "grainlab: warning: stage '{}': inertia number up to {:.3g}, above {} "
                   "(quasi-static); slow the loading down\n",
                   stage, inertia_number, analysis::quasi_static_inertia_number);
}

// The sample at the end of a stage: its particles (sample-<stage>.csv) and its whole state
// (sample-<stage>.state), from which a later scenario continues bit for bit.
void write_stage_sample(const std::filesystem::path& outdir, const std::string& stage,
                        const engine::Simulation& sim) {
    io::AtomicFile particles(outdir / ("sample-" + stage + ".csv"));
    io::write_particle_csv(particles.stream(), sim.particles(), sim.materials());
    particles.commit();
    io::AtomicFile state(outdir / ("sample-" + stage + ".state"));
    sim.save_state(state.stream());
    state.commit();
}

}  // namespace

int run_command(const std::filesystem::path& scenario_file, const std::filesystem::path& outdir,
                std::ostream& log) {
    RunSummary summary(scenario_file.string());
    std::string current_stage;
    bool outdir_ready = false;
    auto body = [&]() -> int {
        std::error_code ec;
        std::filesystem::create_directories(outdir, ec);
        if (ec || !std::filesystem::is_directory(outdir))
            throw InputError(fmt::format("{}: cannot create the output folder: {}", outdir.string(),
                                         ec ? ec.message() : "not a folder"));
        outdir_ready = true;
        // A summary from an earlier run must never pass for this one's.
        std::filesystem::remove(outdir / "summary.json");

        const io::Scenario scenario = io::read_scenario(scenario_file);
        summary.set_scenario(scenario);
        // Files of an earlier run of these stages must not pass for this run's either.
        for (const io::Stage& stage : scenario.stages)
            for (const std::string& name : {stage.name + ".csv", "sample-" + stage.name + ".csv",
                                            "sample-" + stage.name + ".state"}) {
                std::filesystem::remove(outdir / name);
                std::filesystem::remove(outdir / (name + ".partial"));
            }
        for (const io::Stage& stage : scenario.stages)
            remove_vtk_snapshots(outdir / "vtk", stage.name);
        PreparedRun run = prepare_run(scenario);
        engine::Simulation& sim = *run.simulation;
        summary.set_run(run.time_step, sim, run.sample);
        fmt::print(log, "grainlab {}: {} ({} particles, {} law, {} stage{})\n", GRAINLAB_VERSION,
                   scenario_file.string(), sim.particles().size(),
                   io::law_name(scenario.simulation.law), scenario.stages.size(),
                   scenario.stages.size() == 1 ? "" : "s");
        describe_time_step(log, run.time_step);

        for (std::size_t k = 0; k < scenario.stages.size(); ++k) {
            const io::Stage& stage = scenario.stages[k];
            current_stage = stage.name;
            const std::filesystem::path csv = outdir / (stage.name + ".csv");
            io::StageSeriesCsv series(csv, io::SeriesLayout::of(sim, stage.protocol));
            std::optional<VtkSnapshots> snapshots;
            if (stage.vtk_interval > 0)
                snapshots.emplace(outdir / "vtk", stage.name, stage.vtk_interval, sim.step_count());
            // What the stage sets up (a servo, a cell loading) is checked as it starts, and a
            // servo is found unloadable only while it runs: name the stage that asked for it.
            StageResult result = [&] {
                try {
                    return run_stage(sim, stage, stage_steps(stage, sim.settings().time_step),
                                     series, log, snapshots ? &*snapshots : nullptr);
                } catch (const InputError& e) {
                    throw InputError(fmt::format("{}: stages[{}] ('{}'): {}",
                                                 scenario_file.string(), k, stage.name, e.what()));
                }
            }();
            series.commit();
            merge_results(result.results, stage_results(stage.protocol, series.written()));
            warn_if_not_quasi_static(log, stage.name, series.peak_inertia_number());
            write_stage_sample(outdir, stage.name, sim);
            summary.add_stage(result);
            fmt::print(log, "stage '{}' done: {} steps, Z = {:.4g}, energy_error_rel = {:+.3e}\n",
                       stage.name, result.steps, result.observation.coordination,
                       relative_energy_error(result.ledger));
        }
        current_stage.clear();
        io::write_file_atomically(outdir / "summary.json", summary.complete());
        fmt::print(log, "results in {}\n", outdir.string());
        return 0;
    };
    auto on_failure = [&](const std::string& message, int status) {
        if (!outdir_ready) return;
        try {
            io::write_file_atomically(outdir / "summary.json",
                                      summary.failed(message, status, current_stage));
        } catch (const std::exception& e) {
            fmt::print(log, "grainlab: could not write the failed summary either: {}\n", e.what());
        }
    };
    return guarded(log, body, on_failure);
}

int check_command(const std::filesystem::path& scenario_file, std::ostream& out,
                  std::ostream& log) {
    auto body = [&]() -> int {
        const io::Scenario scenario = io::read_scenario(scenario_file);
        const PreparedRun run = prepare_run(scenario);
        fmt::print(out, "{}: valid: {} particles, {} law, {} stage{}\n", scenario_file.string(),
                   run.simulation->particles().size(), io::law_name(scenario.simulation.law),
                   scenario.stages.size(), scenario.stages.size() == 1 ? "" : "s");
        describe_time_step(out, run.time_step);
        for (const io::Stage& stage : scenario.stages)
            fmt::print(out, "  stage '{}': {} steps\n", stage.name,
                       stage_steps(stage, run.time_step.value));
        return 0;
    };
    return guarded(log, body, [](const std::string&, int) {});
}

}  // namespace grainlab::lab
