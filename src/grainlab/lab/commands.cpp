#include "grainlab/lab/commands.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fstream>
#include <optional>

#include "grainlab/analysis/inertia_number.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/io/folder_lock.hpp"
#include "grainlab/io/particle_csv_writer.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/boundary_smoothing.hpp"
#include "grainlab/lab/deposit_results.hpp"
#include "grainlab/lab/interruption.hpp"
#include "grainlab/lab/output_estimate.hpp"
#include "grainlab/lab/result_validity.hpp"
#include "grainlab/lab/run_summary.hpp"
#include "grainlab/lab/sample_builder.hpp"
#include "grainlab/lab/stage_checkpoints.hpp"
#include "grainlab/lab/stage_progress.hpp"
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
    } catch (const Interrupted& e) {
        message = e.what();
        status = e.exit_status();
    } catch (const InputError& e) {
        message = e.what();
        status = exit_input_error;
    } catch (const NumericalError& e) {
        message = fmt::format("numerical failure: {}", e.what());
        status = exit_numerical_error;
    } catch (const OutputError& e) {
        message = fmt::format("output failed: {}", e.what());
        status = exit_output_error;
    } catch (const std::filesystem::filesystem_error& e) {
        // Inputs are checked by their readers: what is left is the output folder's.
        message = fmt::format("output failed: {}", e.what());
        status = exit_output_error;
    } catch (const std::exception& e) {
        message = e.what();
        status = 1;
    }
    fmt::print(log, "grainlab: error: {}\n", message);
    on_failure(message, status);
    return status;
}

// Once per stage: particles that left the box through a face that is not a wall (a closed,
// non-periodic face of [box] holds nothing back; io/scenario.hpp).
void warn_if_particles_left_the_box(std::ostream& log, const std::string& stage,
                                    const io::Scenario& scenario, const engine::Simulation& sim) {
    if (!scenario.box) return;
    std::size_t outside = 0;
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) outside += scenario.box->axis_outside(p.position[i]) >= 0;
    if (outside > 0)
        fmt::print(log,
                   "grainlab: warning: stage '{}': {} particle{} left [box] through its "
                   "non-periodic faces, which are not walls (add [[walls]] to hold them)\n",
                   stage, outside, outside == 1 ? "" : "s");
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

// Where an interrupted or killed run goes on: the first stage not completed, the summary
// entries of those that were, the state the stage starts from (or, for an axial test, its
// newest checkpoint, lab/stage_checkpoints.hpp, with its progress).
struct ResumePoint {
    std::size_t first_stage = 0;
    nlohmann::ordered_json completed_stages;
    std::filesystem::path checkpoint;
    std::optional<StageProgress> progress;
    nlohmann::json scenario_echo;
    std::string scenario_as_written;  // as the interrupted run's summary names it
    std::vector<io::ScenarioOverride> overrides;
};

// Removes the files a stage writes, so that an earlier run's never pass for this one's.
void remove_stage_outputs(const std::filesystem::path& outdir, const std::string& stage) {
    for (const std::string& name : {stage + ".csv", "sample-" + stage + ".csv",
                                    "sample-" + stage + ".state"}) {
        std::filesystem::remove(outdir / name);
        std::filesystem::remove(outdir / (name + ".partial"));
    }
    remove_vtk_snapshots(outdir / "vtk", stage);
    ShearMicromechanics::remove_outputs(outdir, stage);
}

// Removes OUTDIR/*.partial (and those of its subfolders).
void remove_partial_files(const std::filesystem::path& outdir) {
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(outdir, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
        if (it->path().extension() == ".partial") std::filesystem::remove(it->path(), ec);
}

int run_scenario(const std::filesystem::path& scenario_file, const std::filesystem::path& outdir,
                 std::ostream& log, const std::vector<io::ScenarioOverride>& overrides,
                 const std::optional<ResumePoint>& resume) {
    RunSummary summary(resume ? resume->scenario_as_written : scenario_file.string());
    const std::string scenario_path = std::filesystem::absolute(scenario_file).string();
    StageCheckpoints checkpoints(outdir);
    std::string current_stage;
    long long interrupted_stage_steps = 0;  // > 0 once an axial test saved its progress
    bool outdir_ready = false;
    std::optional<io::FolderLock> lock;  // held until the run ends
    auto take_folder = [&] {
        std::error_code ec;
        std::filesystem::create_directories(outdir, ec);
        if (ec || !std::filesystem::is_directory(outdir))
            throw InputError(fmt::format("{}: cannot create the output folder: {}", outdir.string(),
                                         ec ? ec.message() : "not a folder"));
        lock.emplace(outdir);  // before anything is written: the folder may be another run's
        outdir_ready = true;
        // A summary, or a report, from an earlier run must never pass for this one's.
        std::filesystem::remove(outdir / "summary.json");
        std::filesystem::remove(outdir / "report.html");
        std::filesystem::remove_all(outdir / "report");
    };
    auto body = [&]() -> int {
        // A fresh run takes its folder first (a failed one leaves a failed summary); a resumed
        // run is checked in full first (its scenario unchanged, its checkpoint readable), so
        // that a refusal leaves the interrupted run as it was and can still be resumed.
        if (!resume) take_folder();
        const io::Scenario scenario = io::read_scenario(scenario_file, overrides);
        if (resume && nlohmann::json(scenario.echo) != resume->scenario_echo)
            throw InputError(fmt::format(
                "{}: the scenario has changed since the interrupted run in {}; run it afresh "
                "(without --resume)",
                scenario_file.string(), outdir.string()));
        std::optional<PreparedRun> resumed;
        if (resume) {
            resumed = prepare_run(scenario);
            std::ifstream in(resume->checkpoint, std::ios::binary);
            resumed->simulation->restore_state(in, resume->checkpoint.string());
            take_folder();
        }
        summary.set_scenario(scenario);
        const std::size_t first_stage = resume ? resume->first_stage : 0;
        for (std::size_t k = first_stage; k < scenario.stages.size(); ++k)
            remove_stage_outputs(outdir, scenario.stages[k].name);
        PreparedRun run = resumed ? std::move(*resumed) : prepare_run(scenario);
        engine::Simulation& sim = *run.simulation;
        MeasuredConstants measured;  // G and kappa of the probes, for later work equations
        if (resume) {
            summary.add_completed_stages(resume->completed_stages);
            for (const auto& done : resume->completed_stages)
                measured.learn(done.value("name", ""), done.value("results", nlohmann::ordered_json{}));
        } else {
            io::AtomicFile checkpoint(outdir / "checkpoint-start.state");
            sim.save_state(checkpoint.stream());
            checkpoint.commit();
        }
        // An earlier run's (a resumed stage keeps the one it goes on from until it is done).
        if (!resume) checkpoints.remove_all();
        summary.set_run(run.time_step, sim, run.sample);
        fmt::print(
            log, "grainlab {}: {} ({} particles, {} law, {} stage{}){}\n", GRAINLAB_VERSION,
            scenario_file.string(), sim.particles().size(), io::law_name(scenario.simulation.law),
            scenario.stages.size(), scenario.stages.size() == 1 ? "" : "s",
            resume ? fmt::format(", resumed at stage '{}'{}", scenario.stages[first_stage].name,
                                 resume->progress ? fmt::format(" after {} of its steps",
                                                                resume->progress->steps_done)
                                                  : "")
                   : "");
        describe_time_step(log, run.time_step);
        warn_if_short_of_space(outdir, estimate_output_bytes(scenario, sim), log);
        watch_for_interruption();

        for (std::size_t k = first_stage; k < scenario.stages.size(); ++k) {
            const io::Stage& stage = scenario.stages[k];
            current_stage = stage.name;
            const std::filesystem::path csv = outdir / (stage.name + ".csv");
            io::StageSeriesCsv series(csv, io::SeriesLayout::of(sim, stage.protocol));
            std::optional<VtkSnapshots> snapshots;
            if (stage.vtk_interval > 0)
                snapshots.emplace(outdir / "vtk", stage.name, stage.vtk_interval, sim.step_count());
            std::optional<ShearMicromechanics> micromechanics;
            if (ShearMicromechanics::applies(stage.protocol))
                micromechanics.emplace(outdir, stage);
            const StageProgress* progress =
                resume && resume->progress && k == first_stage ? &*resume->progress : nullptr;
            io::write_file_atomically(outdir / "summary.json",
                                      summary.running(stage.name, scenario_path));
            auto save_checkpoint = [&](long long stage_steps) {
                checkpoints.save(sim, {stage.name, 0, stage_steps, series.written(),
                                       micromechanics ? micromechanics->peak() : std::nullopt});
            };
            CheckpointSchedule schedule(scenario.checkpoint);
            std::function<void(long long)> periodic_checkpoint;
            const bool resumable = resumable_mid_stage(stage, sim);
            if (resumable)
                periodic_checkpoint = [&](long long stage_steps) {
                    if (schedule.due(stage_steps)) save_checkpoint(stage_steps);
                };
            // The dissipation roses need each contact's friction from the stage's start; a
            // test resumed mid-stage has it in its saved state, and its peak so far.
            if (!progress) sim.track_pair_friction(micromechanics.has_value());
            if (progress && micromechanics) micromechanics->resume_from(progress->peak);
            // What the stage sets up (a servo, a cell loading) is checked as it starts, and a
            // servo is found unloadable only while it runs: name the stage that asked for it.
            std::optional<SmoothedWallSeries> smoothing;
            if (stage.boundary_smoothing > 0 && runs_step_by_step(stage)) {
                if (progress)
                    fmt::print(log, "warning: stage '{}' goes on from a checkpoint: its steps "
                                    "before it are not saved, so {}_smoothed.csv is not written\n",
                               stage.name, stage.name);
                else
                    smoothing.emplace(outdir / (stage.name + "_smoothed.csv"), sim,
                                      stage.boundary_smoothing);
            }
            const std::function<void(long long)> each_step = [&](long long stage_steps) {
                if (smoothing) {
                    smoothing->record(sim);
                    smoothing->mark_rows(series.written());
                }
                if (periodic_checkpoint) periodic_checkpoint(stage_steps);
            };
            StageResult result = [&] {
                try {
                    return run_stage(sim, stage, stage_steps(stage, sim.settings().time_step),
                                     series, log, snapshots ? &*snapshots : nullptr,
                                     micromechanics ? &*micromechanics : nullptr, progress,
                                     each_step);
                } catch (const Interrupted& e) {
                    fmt::print(log, "grainlab: stage '{}' stopped at step {} (t = {:.6g} s)\n",
                               stage.name, sim.step_count(), sim.time());
                    if (resumable && series.rows() > 0) {
                        save_checkpoint(e.stage_steps());
                        interrupted_stage_steps = e.stage_steps();
                    }
                    throw;
                } catch (const InputError& e) {
                    throw InputError(fmt::format("{}: stages[{}] ('{}'): {}",
                                                 scenario_file.string(), k, stage.name, e.what()));
                }
            }();
            series.commit();
            if (smoothing) smoothing->finish(sim, series.written());
            ResultsReading reading;
            if (stage.loading && stage.loading->extension) reading.sense = AxialSense::extension;
            reading.steady_state = stage.stop.steady_criteria;
            merge_results(result.results, stage_results(stage.protocol, series.written(), reading));
            if (micromechanics)
                merge_results(result.results, micromechanics->finish(sim, series.written(),
                                                                     result.results, measured));
            if (scenario.pluviation)
                merge_results(result.results, deposit_results(sim.particles(), *scenario.pluviation));
            const ResultValidity validity = result_validity(stage, result.results, series.written());
            add_validity(result.results, validity);
            for (const std::string& line : validity.warnings(stage.name))
                fmt::print(log, "warning: {}\n", line);
            measured.learn(stage.name, result.results);
            // A consolidation from a gas is dynamic by design; the check is for the tests.
            if (stage.protocol != io::Protocol::consolidation)
                warn_if_not_quasi_static(log, stage.name, series.peak_inertia_number());
            warn_if_particles_left_the_box(log, stage.name, scenario, sim);
            write_stage_sample(outdir, stage.name, sim);
            summary.add_stage(result);
            checkpoints.remove_all();  // the stage's end state is its sample-<stage>.state
            fmt::print(log,
                       "stage '{}' done: {} steps, Z = {:.4g}, stage energy_error_rel = {:+.3e} "
                       "(cumulative since the first stage {:+.3e})\n",
                       stage.name, result.steps, result.observation.coordination,
                       energy::stage_balance(result.start_ledger, result.ledger).relative(),
                       energy::cumulative_relative_error(result.ledger));
        }
        current_stage.clear();
        io::write_file_atomically(outdir / "summary.json", summary.complete());
        fmt::print(log, "results in {}\n", outdir.string());
        return 0;
    };
    auto on_failure = [&](const std::string& message, int status) {
        if (!outdir_ready) return;
        // A full disk: the unfinished files go, to make room for the summary that says so.
        if (status == exit_output_error) remove_partial_files(outdir);
        try {
            const bool interrupted = status > 128;
            io::write_file_atomically(
                outdir / "summary.json",
                interrupted ? summary.interrupted(message, status, current_stage, scenario_path,
                                                  interrupted_stage_steps)
                            : summary.failed(message, status, current_stage));
            if (interrupted)
                fmt::print(log, "grainlab: continue with: grainlab run --resume {}\n",
                           outdir.string());
        } catch (const std::exception& e) {
            fmt::print(log, "grainlab: could not write the failed summary either: {}\n", e.what());
        }
    };
    return guarded(log, body, on_failure);
}

}  // namespace

int run_command(const std::filesystem::path& scenario_file, const std::filesystem::path& outdir,
                std::ostream& log, const std::vector<io::ScenarioOverride>& overrides) {
    return run_scenario(scenario_file, outdir, log, overrides, std::nullopt);
}

int resume_command(const std::filesystem::path& outdir, std::ostream& log) {
    std::filesystem::path scenario_file;
    ResumePoint point;
    const int status = guarded(
        log,
        [&]() -> int {
            const std::filesystem::path file = outdir / "summary.json";
            std::ifstream in(file);
            if (!in) throw InputError(fmt::format("{}: no summary.json of a run to resume", outdir.string()));
            nlohmann::ordered_json summary;
            try {
                summary = nlohmann::ordered_json::parse(in);
            } catch (const std::exception& e) {
                throw InputError(fmt::format("{}: not a summary: {}", file.string(), e.what()));
            }
            const std::string run_status = summary.value("status", "");
            if (run_status != "interrupted" && run_status != "running")
                throw InputError(fmt::format(
                    "{}: status: expected \"interrupted\" (a run stopped by Ctrl-C or SIGTERM) "
                    "or \"running\" (a run killed), found \"{}\"",
                    file.string(), run_status));
            // A field the interrupted run wrote, read with the summary named when it is not.
            auto field = [&](const char* key, nlohmann::json::value_t type) {
                if (!summary.contains(key) || summary.at(key).type() != type)
                    throw InputError(fmt::format("{}: {}: missing or of the wrong type; not the "
                                                 "summary of a grainlab run to resume",
                                                 file.string(), key));
                return summary.at(key);
            };
            using value_t = nlohmann::json::value_t;
            if (run_status == "running") {
                // Killed, or still running: then the folder is held and the resume refused.
                io::FolderLock unheld(outdir);
                fmt::print(log, "grainlab: {} ended without a word (killed?); going on from its "
                                "newest checkpoint\n", outdir.string());
            }
            scenario_file = field("scenario_path", value_t::string).get<std::string>();
            point.scenario_as_written = field("scenario_file", value_t::string).get<std::string>();
            point.completed_stages = field("stages", value_t::array);
            point.first_stage = point.completed_stages.size();
            point.checkpoint =
                point.first_stage == 0
                    ? outdir / "checkpoint-start.state"
                    : outdir / ("sample-" + point.completed_stages.back().value("name", "") +
                                ".state");
            point.scenario_echo = nlohmann::json::parse(field("scenario", value_t::object).dump());
            for (const auto& text : summary.value("overrides", nlohmann::ordered_json::array()))
                point.overrides.push_back(io::parse_override(text.get<std::string>()));
            // An axial test goes on from its newest checkpoint, the others from their start.
            if (auto newest = StageCheckpoints(outdir).newest(
                    field("resume_stage", value_t::string).get<std::string>())) {
                point.checkpoint = newest->state;
                point.progress = std::move(newest->progress);
            }
            if (!std::filesystem::is_regular_file(point.checkpoint))
                throw InputError(fmt::format("{}: the checkpoint to resume from is missing",
                                             point.checkpoint.string()));
            return 0;
        },
        [](const std::string&, int) {});
    if (status != 0) return status;
    return run_scenario(scenario_file, outdir, log, point.overrides, point);
}

int check_command(const std::filesystem::path& scenario_file, std::ostream& out, std::ostream& log,
                  const std::vector<io::ScenarioOverride>& overrides) {
    auto body = [&]() -> int {
        const io::Scenario scenario = io::read_scenario(scenario_file, overrides);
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
