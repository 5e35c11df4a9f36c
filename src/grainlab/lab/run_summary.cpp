#include "grainlab/lab/run_summary.hpp"

#include "grainlab/analysis/stress_invariants.hpp"
#include "grainlab/energy/stage_balance.hpp"

#ifndef GRAINLAB_VERSION
#define GRAINLAB_VERSION "unknown"
#endif

namespace grainlab::lab {

using json = nlohmann::ordered_json;

RunSummary::RunSummary(const std::string& scenario_file) {
    head_["status"] = "running";
    head_["grainlab_version"] = GRAINLAB_VERSION;
    head_["scenario_file"] = scenario_file;
}

void RunSummary::set_scenario(const io::Scenario& s) {
    head_["law"] = io::law_name(s.simulation.law);
    head_["tangential"] =
        s.simulation.tangential == contact::TangentialForm::total ? "total" : "incremental";
    head_["contact_onset"] = s.simulation.balanced_onsets ? "balanced" : "law";
    head_["seed"] = s.simulation.seed;
    json materials = json::array();
    // In SI, with the default wall material if added; only the elastic constants of the run's
    // law (a default of the other law's never ran, so it is not echoed).
    const bool hertz = s.simulation.law == contact::LawKind::hertz_mindlin;
    for (const auto& m : s.materials) {
        json material = {{"name", m.name}, {"density", m.density}};
        if (hertz) {
            material["shear_modulus"] = m.shear_modulus;
            material["poisson_ratio"] = m.poisson_ratio;
        } else {
            material["normal_stiffness"] = m.normal_stiffness;
            material["shear_stiffness"] = m.shear_stiffness;
        }
        material["friction"] = m.friction;
        material["restitution"] = m.restitution;
        materials.push_back(material);
    }
    head_["materials"] = materials;
    // What --set changed (the echo shows the values that ran); resume applies them again.
    if (!s.overrides.empty()) {
        json overrides = json::array();
        for (const auto& o : s.overrides) overrides.push_back(o.text());
        head_["overrides"] = overrides;
    }
    echo_ = s.echo;
}

void RunSummary::set_run(const TimeStepChoice& dt, const engine::Simulation& sim,
                         const nlohmann::ordered_json& sample) {
    head_["particle_count"] = sim.particles().size();
    head_["time_step"] = {{"value", dt.value},
                          {"estimate", dt.estimate},
                          {"safety_factor", dt.safety},
                          {"mode", dt.mode},
                          {"basis", dt.basis}};
    head_["skin"] = sim.settings().skin;
    head_["sample"] = sample;
}

void RunSummary::add_stage(const StageResult& r) {
    json ledger = json::object();
    const auto values = r.ledger.values();
    for (std::size_t k = 0; k < values.size(); ++k)
        ledger[std::string(energy::EnergyLedger::column_names[k])] = values[k];
    ledger["initial_energy"] = r.ledger.initial_energy;
    const auto& o = r.observation;
    const energy::StageBalance balance = energy::stage_balance(r.start_ledger, r.ledger);
    json stage = {{"name", r.name},
                  {"steps", r.steps},
                  {"first_step", r.first_step},
                  {"last_step", r.last_step},
                  {"time", r.end_time - r.start_time},
                  {"end_time", r.end_time},
                  {"time_series", r.name + ".csv"},
                  {"rows", r.rows},
                  {"damping",
                   {{"local", r.damping.local_coefficient}, {"viscous", r.damping.viscous_rate}}},
                  {"gravity", {r.gravity.x, r.gravity.y, r.gravity.z}},
                  {"final_particles", "sample-" + r.name + ".csv"},
                  {"ledger", ledger},
                  // The stage's own balance; the ledger above is cumulative.
                  {"energy_error_rel", balance.relative()},
                  {"energy_error_stage", balance.error},
                  {"energy_error_rel_cumulative", energy::cumulative_relative_error(r.ledger)},
                  {"contacts", o.contacts},  // particle pairs (wall contacts apart, below)
                  {"Z", o.coordination},
                  {"Zm", o.mechanical_coordination},
                  {"sliding_fraction", o.sliding_fraction}};
    if (o.has_stress) {
        stage["p"] = analysis::mean_stress(o.stress, o.planar);
        stage["q"] = analysis::deviator_stress(o.stress, o.planar);
        stage["eta"] = analysis::stress_ratio(o.stress, o.planar);
        stage["void_ratio"] = o.void_ratio;
        stage["porosity"] = o.void_ratio / (1.0 + o.void_ratio);
    }
    if (!r.walls.empty()) {
        std::size_t wall_contacts = 0;
        json walls = json::array();
        for (const engine::WallReading& w : r.walls) {
            wall_contacts += w.contacts;
            walls.push_back({{"name", w.name},
                             {"contacts", w.contacts},
                             {"force", {w.force.x, w.force.y, w.force.z}},
                             {"stress", w.stress},
                             {"area", w.area},
                             {"position", w.position}});
        }
        stage["wall_contacts"] = wall_contacts;
        stage["walls"] = walls;
    }
    if (!r.results.empty()) stage["results"] = r.results;
    stages_.push_back(stage);
}

std::string RunSummary::complete() const {
    json out = head_;
    out["status"] = "complete";
    out["stages"] = stages_;
    out["scenario"] = echo_;
    return out.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

json RunSummary::ended_early(const char* status, std::string_view message, int exit_status,
                             std::string_view stage) const {
    json out = head_;
    out["status"] = status;
    out["exit_status"] = exit_status;
    out["error"] = std::string(message);
    if (!stage.empty()) out["failed_stage"] = std::string(stage);
    out["stages"] = stages_;  // the stages that completed
    out["scenario"] = echo_;
    return out;
}

std::string RunSummary::failed(std::string_view message, int exit_status,
                               std::string_view stage) const {
    return ended_early("failed", message, exit_status, stage)
               .dump(2, ' ', false, json::error_handler_t::replace) +
           "\n";
}

std::string RunSummary::interrupted(std::string_view message, int exit_status,
                                    std::string_view stage, const std::string& scenario_path,
                                    long long resume_stage_steps) const {
    json out = ended_early("interrupted", message, exit_status, stage);
    out["resume_stage"] = std::string(stage);
    if (resume_stage_steps > 0) out["resume_stage_steps"] = resume_stage_steps;
    out["scenario_path"] = scenario_path;
    return out.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string RunSummary::running(std::string_view stage, const std::string& scenario_path) const {
    json out = head_;
    out["stages"] = stages_;
    out["scenario"] = echo_;
    out["resume_stage"] = std::string(stage);
    out["scenario_path"] = scenario_path;
    return out.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

void RunSummary::add_completed_stages(const nlohmann::ordered_json& stages) {
    for (const auto& s : stages) stages_.push_back(s);
}

}  // namespace grainlab::lab
