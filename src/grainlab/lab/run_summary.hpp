#pragma once
// summary.json: what ran (scenario echo, version, law, time step, particle count) and what
// came out of each stage (steps, time, final ledger, relative energy error, coordination,
// stresses where the box is periodic), with "status": "complete" only for a finished run.
// No wall-clock values: the same scenario and seed give the same bytes.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "grainlab/engine/simulation.hpp"
#include "grainlab/io/scenario.hpp"
#include "grainlab/lab/sample_builder.hpp"
#include "grainlab/lab/stage_runner.hpp"

namespace grainlab::lab {

class RunSummary {
  public:
    explicit RunSummary(const std::string& scenario_file);

    void set_scenario(const io::Scenario& scenario);
    void set_run(const TimeStepChoice& time_step, const engine::Simulation& sim,
                 const nlohmann::ordered_json& sample);
    void add_stage(const StageResult& result);

    std::string complete() const;
    std::string failed(std::string_view message, int exit_status, std::string_view stage) const;
    // A run stopped by a signal: "status": "interrupted", the stage to resume, the steps of
    // it taken when it goes on from there (resume_stage_steps, lab/stage_progress.hpp; 0: from
    // its start) and the scenario's absolute path (for grainlab run --resume).
    std::string interrupted(std::string_view message, int exit_status, std::string_view stage,
                            const std::string& scenario_path, long long resume_stage_steps) const;
    // While the run goes on, from the start of each stage: "status": "running", the stages
    // done, the stage running (resume_stage) and the scenario's absolute path. A run killed
    // (kill -9, a crash of the machine) leaves it, and `grainlab run --resume` continues from
    // it once no process holds the folder (io/folder_lock.hpp).
    std::string running(std::string_view stage, const std::string& scenario_path) const;
    // The entries of stages an interrupted run completed (when it is resumed).
    void add_completed_stages(const nlohmann::ordered_json& stages);

  private:
    // The summary of a run that did not complete: its status, the error and the stages done.
    nlohmann::ordered_json ended_early(const char* status, std::string_view message,
                                       int exit_status, std::string_view stage) const;

    nlohmann::ordered_json head_ = nlohmann::ordered_json::object();
    nlohmann::ordered_json stages_ = nlohmann::ordered_json::array();
    nlohmann::ordered_json echo_;
};

}  // namespace grainlab::lab
