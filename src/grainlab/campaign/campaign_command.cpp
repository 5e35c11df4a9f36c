#include "grainlab/campaign/command_errors.hpp"
#include "grainlab/campaign/campaign_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grainlab/campaign/campaign_file.hpp"
#include "grainlab/campaign/main_effects.hpp"
#include "grainlab/campaign/process_pool.hpp"
#include "grainlab/campaign/results_table.hpp"
#include "grainlab/campaign/run_folder.hpp"
#include "grainlab/campaign/slurm_array.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/io/atomic_file.hpp"
#include "grainlab/io/folder_lock.hpp"
#include "grainlab/lab/commands.hpp"

#ifndef GRAINLAB_VERSION
#define GRAINLAB_VERSION "unknown"
#endif

namespace grainlab::campaign {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// The responses analysed when the campaign names none: the strength, stiffness and
// dilatancy of every stage that has them, and each stage's friction and balance.
std::vector<std::string> default_responses(const std::vector<std::string>& columns) {
    std::vector<std::string> out;
    for (const std::string& c : columns)
        for (const char* tail : {".results.phi_peak_deg", ".results.E50_Pa",
                                 ".results.psi_dilatancy_deg", ".ledger.E_friction",
                                 ".ledger.W_boundary", ".energy_error_rel"})
            if (c.size() > std::string_view(tail).size() && c.ends_with(tail)) out.push_back(c);
    return out;
}

SignalToNoise signal_to_noise_kind(const std::string& name) {
    return name == "smaller" ? SignalToNoise::smaller
           : name == "nominal" ? SignalToNoise::nominal
                               : SignalToNoise::larger;
}

void print_design(std::ostream& out, const CampaignFile& cf, const std::vector<Variant>& variants) {
    fmt::print(out, "campaign {}: {} design{}, {} variants of {}\n", cf.file.string(),
               design_name(cf.design.kind),
               cf.design.array.empty() ? "" : " (" + cf.design.array + ")", variants.size(),
               cf.scenario.string());
    std::string header = fmt::format("{:>4}", "id");
    for (const Factor& f : cf.factors) header += fmt::format("  {:>14}", f.name);
    fmt::print(out, "{}\n", header);
    for (const Variant& v : variants) {
        std::string row = fmt::format("{:>4}", v.id);
        for (const std::string& label : v.labels) row += fmt::format("  {:>14}", label);
        fmt::print(out, "{}\n", row);
    }
}

std::string status_of_exit(int exit_status) {
    switch (exit_status) {
        case 0: return "complete";
        case exit_input_error: return "invalid";
        case exit_numerical_error: return "numerical_failure";
        case 130:
        case 143: return "interrupted";
        case 137: return "killed";
        default: return "failed";
    }
}

// The last "grainlab: error: ..." line of a run's log.
std::string error_in_log(const fs::path& log) {
    std::ifstream in(log);
    std::string line, error;
    while (std::getline(in, line))
        if (line.rfind("grainlab: error: ", 0) == 0) error = line.substr(17);
    return error;
}

std::vector<std::string> override_texts(const Variant& v) {
    std::vector<std::string> texts;
    for (const auto& o : v.overrides) texts.push_back(o.text());
    return texts;
}

VariantOutcome outcome_of(const fs::path& run_dir, int exit_status) {
    VariantOutcome o;
    o.exit_status = exit_status;
    o.status = status_of_exit(exit_status);
    o.summary = read_json(run_dir / "summary.json");
    if (exit_status == 0 && !(o.summary.is_object() && o.summary.value("status", "") == "complete"))
        o.status = "failed";
    if (o.status != "complete") {
        o.error = o.summary.is_object() ? o.summary.value("error", "") : "";
        if (o.error.empty()) o.error = error_in_log(run_dir / "run.log");
    }
    return o;
}

json campaign_json(const CampaignFile& cf, const std::vector<Variant>& variants,
                   const std::vector<VariantOutcome>& outcomes,
                   const std::string& slurm_job = "") {
    json factors = json::array();
    for (const Factor& f : cf.factors) {
        json levels = json::array();
        for (const Level& l : f.levels) levels.push_back(l.label);
        json factor = {{"name", f.name}};
        if (!f.key.empty()) factor["key"] = f.key;
        if (!levels.empty()) factor["levels"] = levels;
        if (cf.design.kind == DesignKind::latin_hypercube) {
            factor["range"] = {f.low, f.high};
            factor["unit"] = f.unit;
            factor["scale"] = f.log_scale ? "log" : "linear";
        }
        factors.push_back(factor);
    }
    json design = {{"kind", design_name(cf.design.kind)}};
    if (!cf.design.array.empty()) design["array"] = cf.design.array;
    if (cf.design.kind == DesignKind::latin_hypercube) {
        design["samples"] = cf.design.samples;
        design["seed"] = cf.design.seed;
    }
    json list = json::array();
    for (std::size_t v = 0; v < variants.size(); ++v) {
        json item = {{"id", variants[v].id},
                     {"levels", variants[v].labels},
                     {"overrides", override_texts(variants[v])},
                     {"status", outcomes[v].status}};
        if (outcomes[v].exit_status >= 0) item["exit_status"] = outcomes[v].exit_status;
        if (!outcomes[v].error.empty()) item["error"] = outcomes[v].error;
        list.push_back(item);
    }
    json out = {{"grainlab_version", GRAINLAB_VERSION},
                {"campaign_file", cf.file.string()},
                {"scenario", cf.scenario.string()},
                {"design", design},
                {"factors", factors},
                {"threads_per_run", cf.threads}};
    if (!slurm_job.empty()) out["scheduler"] = {{"kind", "slurm"}, {"job_id", slurm_job}};
    out["variants"] = list;
    return out;
}

std::string main_effects_csv(const CampaignFile& cf, const std::vector<Variant>& variants,
                             const ResultsTable& table) {
    std::vector<std::string> responses =
        cf.responses.empty() ? default_responses(table.result_columns()) : cf.responses;
    std::string out =
        "response,factor,level,runs,mean,signal_to_noise_db,range,sum_of_squares,"
        "contribution_percent\n";
    for (const std::string& r : responses) {
        std::vector<std::optional<double>> values;
        for (std::size_t v = 0; v < variants.size(); ++v) values.push_back(table.number(v, r));
        const ResponseAnalysis a =
            analyse_response(r, values, variants, cf.factors, signal_to_noise_kind(cf.signal_to_noise));
        for (const FactorEffect& f : a.factors)
            for (const LevelEffect& l : f.levels)
                out += fmt::format("{},{},{},{},{},{},{},{},{}\n", csv_field(r),
                                   csv_field(f.factor), csv_field(l.label), l.runs,
                                   l.mean, l.signal_to_noise_db, f.range, f.sum_of_squares,
                                   f.contribution_percent);
        out += fmt::format("{},error,,{},{},,,{},{}\n", csv_field(r), a.runs, a.mean,
                           a.total_sum_of_squares, a.error_percent);
    }
    return out;
}

int plan(const CampaignFile& cf, const std::vector<Variant>& variants, std::ostream& out) {
    std::size_t invalid = 0;
    for (const Variant& v : variants) {
        std::ostringstream quiet, errors;
        const int status = lab::check_command(cf.scenario, quiet, errors, v.overrides);
        std::string message = errors.str();
        if (message.rfind("grainlab: error: ", 0) == 0) message = message.substr(17);
        while (!message.empty() && message.back() == '\n') message.pop_back();
        // "FILE: valid: 1194 particles, hertz_mindlin law, 3 stages" -> what follows "valid: ".
        const std::string described = quiet.str();
        const auto valid = described.find("valid: ");
        const std::string what =
            valid == std::string::npos ? "" : described.substr(valid + 7, described.find('\n', valid) - valid - 7);
        fmt::print(out, "  {}: {}\n", v.id, status == 0 ? "valid: " + what : "invalid: " + message);
        invalid += status != 0;
    }
    fmt::print(out, "{} of {} variants valid\n", variants.size() - invalid, variants.size());
    return invalid == 0 ? 0 : exit_some_variants_failed;
}

void create_campaign_folder(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir / "runs", ec);
    if (ec) throw InputError(fmt::format("{}: cannot create the campaign folder: {}", dir.string(), ec.message()));
}

// The variants to run: all of them, or with --resume those not complete with the same
// overrides (whose outcomes are filled in here).
std::vector<std::size_t> variants_to_run(const CampaignFile& cf, const std::vector<Variant>& variants,
                                         const CampaignOptions& options,
                                         std::vector<VariantOutcome>& outcomes) {
    std::vector<std::size_t> queue;
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const fs::path run_dir = options.outdir / "runs" / variants[v].id;
        const json summary = read_json(run_dir / "summary.json");
        if (options.resume && summary_is_of(summary, cf.scenario, variants[v].overrides) &&
            summary.value("status", "") == "complete") {
            outcomes[v] = outcome_of(run_dir, 0);
            continue;
        }
        queue.push_back(v);
    }
    return queue;
}

// A run of variant v as the pool or an array task starts it: resumed where --resume finds it
// interrupted, else from the start.
std::vector<std::string> variant_arguments(const CampaignFile& cf, const Variant& v,
                                           const fs::path& run_dir, const CampaignOptions& options,
                                           const std::string& binary) {
    const json summary = read_json(run_dir / "summary.json");
    const std::string run_status = summary.is_object() ? summary.value("status", "") : "";
    const bool resumable = options.resume && summary_is_of(summary, cf.scenario, v.overrides) &&
                           (run_status == "interrupted" || run_status == "running");
    return resumable ? resume_arguments(binary, run_dir, cf.threads)
                     : run_arguments(binary, cf.scenario, run_dir, v.overrides, cf.threads);
}

// results.csv and main_effects.csv of the outcomes; the exit status they give.
int write_results(const CampaignFile& cf, const std::vector<Variant>& variants,
                  const std::vector<VariantOutcome>& outcomes, const fs::path& dir,
                  std::ostream& log) {
    const ResultsTable table(cf.factors, variants, outcomes);
    io::write_file_atomically(dir / "results.csv", table.csv());
    if (cf.design.kind != DesignKind::latin_hypercube)
        io::write_file_atomically(dir / "main_effects.csv", main_effects_csv(cf, variants, table));
    std::size_t incomplete = 0;
    for (const auto& o : outcomes) incomplete += o.status != "complete";
    fmt::print(log, "campaign: {} of {} variants complete; results in {}\n",
               variants.size() - incomplete, variants.size(), (dir / "results.csv").string());
    return incomplete == 0 ? 0 : exit_some_variants_failed;
}

// What the variants' folders say now: a finished array task left its exit status; one that
// has not finished is pending (queued) or running (its summary says so).
int collect(const CampaignFile& cf, const std::vector<Variant>& variants, const fs::path& dir,
            std::ostream& log) {
    const json state = read_json(dir / "campaign.json");
    if (!state.is_object())
        throw InputError(fmt::format("{}: not a campaign folder (no campaign.json)", dir.string()));
    const std::string job =
        state.contains("scheduler") ? state["scheduler"].value("job_id", "") : "";
    io::FolderLock lock(dir);
    // A task that Slurm ended without letting it write its status (killed at its time or
    // memory limit, its node lost) shows once the job has left the queue.
    const bool job_ended = !job.empty() && job_is_queued(job) == std::optional<bool>(false);
    std::vector<VariantOutcome> outcomes(variants.size());
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const fs::path run_dir = dir / "runs" / variants[v].id;
        if (const auto status = task_exit_status(run_dir)) {
            outcomes[v] = outcome_of(run_dir, *status);
            continue;
        }
        const json summary = read_json(run_dir / "summary.json");
        const std::string run_status = summary.is_object() ? summary.value("status", "") : "";
        if (summary_is_of(summary, cf.scenario, variants[v].overrides) && run_status == "complete") {
            outcomes[v] = outcome_of(run_dir, 0);  // kept by --resume, or run locally
        } else if (job_ended) {
            outcomes[v].status = run_status == "interrupted" ? "interrupted" : "failed";
            outcomes[v].error = fmt::format(
                "Slurm job {} ended without this task's exit status (killed by the scheduler?); "
                "see {}", job, (dir / "slurm").string());
        } else if (run_status == "running") {
            outcomes[v].status = "running";
        }
    }
    io::write_file_atomically(dir / "campaign.json",
                              campaign_json(cf, variants, outcomes, job).dump(2) + "\n");
    std::size_t finished = 0;
    for (const auto& o : outcomes) finished += o.status != "pending" && o.status != "running";
    fmt::print(log, "campaign: collected {}: {} of {} variants finished\n", dir.string(), finished,
               variants.size());
    return write_results(cf, variants, outcomes, dir, log);
}

int submit_to_slurm(const CampaignFile& cf, const std::vector<Variant>& variants,
                    const CampaignOptions& options, std::ostream& log) {
    const fs::path dir = fs::absolute(options.outdir);
    create_campaign_folder(dir);
    std::string job;
    {
        io::FolderLock lock(dir);
        for (const char* name : {"results.csv", "main_effects.csv"}) fs::remove(dir / name);
        std::vector<VariantOutcome> outcomes(variants.size());
        const std::vector<std::size_t> queue = variants_to_run(cf, variants, options, outcomes);
        if (queue.empty()) {
            fmt::print(log, "campaign: every variant is complete already\n");
            return write_results(cf, variants, outcomes, dir, log);
        }
        const std::string binary = grainlab_binary();
        std::vector<SlurmTask> tasks;
        for (std::size_t v : queue) {
            const fs::path run_dir = dir / "runs" / variants[v].id;
            fs::create_directories(run_dir);
            tasks.push_back({run_dir, variant_arguments(cf, variants[v], run_dir, options, binary)});
        }
        const std::string name = "grainlab-" + cf.file.stem().string();
        io::write_file_atomically(dir / "campaign.json",
                                  campaign_json(cf, variants, outcomes).dump(2) + "\n");
        fmt::print(log, "campaign: submitting {} variants as a Slurm job array{}\n", tasks.size(),
                   options.wait ? ", waiting for it to end" : "");
        job = submit_job_array(dir, name, tasks, cf.threads, cf.slurm);
        io::write_file_atomically(dir / "campaign.json",
                                  campaign_json(cf, variants, outcomes, job).dump(2) + "\n");
        fmt::print(log, "campaign: Slurm job {} ({} tasks, {} cpus each)\n", job, tasks.size(),
                   cf.threads);
    }
    // The folder is free while the array runs: --collect may read it meanwhile.
    if (options.wait) {
        wait_for_job(job);
        return collect(cf, variants, dir, log);
    }
    fmt::print(log, "campaign: gather the results with: grainlab campaign {} -o {} --collect\n",
               cf.file.string(), options.outdir.string());
    return 0;
}

int run_campaign(const CampaignFile& cf, const std::vector<Variant>& variants,
                 const CampaignOptions& options, std::ostream& log) {
    const fs::path& dir = options.outdir;
    create_campaign_folder(dir);
    io::FolderLock lock(dir);
    for (const char* name : {"results.csv", "main_effects.csv"}) fs::remove(dir / name);
    const std::string binary = grainlab_binary();
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    const int jobs = options.jobs.value_or(std::max(1, static_cast<int>(cores) / cf.threads));

    std::vector<VariantOutcome> outcomes(variants.size());
    const std::vector<std::size_t> queue = variants_to_run(cf, variants, options, outcomes);
    auto save_state = [&] {
        io::write_file_atomically(dir / "campaign.json", campaign_json(cf, variants, outcomes).dump(2) + "\n");
    };
    save_state();
    fmt::print(log, "campaign: {} variants to run ({} complete already), {} at a time\n",
               queue.size(), variants.size() - queue.size(), jobs);
    const auto started = std::chrono::steady_clock::now();
    std::size_t next = 0, done = 0, failed = 0;
    ProcessPool pool;
    std::map<std::string, std::size_t> index_of;
    for (std::size_t v = 0; v < variants.size(); ++v) index_of[variants[v].id] = v;
    while (true) {
        while (!pool.interrupted() && next < queue.size() && pool.running() < static_cast<std::size_t>(jobs)) {
            const Variant& v = variants[queue[next++]];
            const fs::path run_dir = dir / "runs" / v.id;
            fs::create_directories(run_dir);
            fs::remove(run_dir / "exit_status");  // an earlier array task's
            pool.start(v.id, variant_arguments(cf, v, run_dir, options, binary), run_dir / "run.log");
            outcomes[index_of[v.id]].status = "running";
        }
        const auto finished = pool.wait_any();
        if (!finished) break;
        const std::size_t v = index_of[finished->id];
        outcomes[v] = outcome_of(dir / "runs" / finished->id, finished->exit_status);
        ++done;
        failed += outcomes[v].status != "complete";
        save_state();
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const double eta = elapsed / static_cast<double>(done) *
                           static_cast<double>(queue.size() - done) / static_cast<double>(jobs);
        fmt::print(log, "campaign: {} {} ({}); {}/{} done, {} running, {} failed, ETA {:.0f} s\n",
                   finished->id, outcomes[v].status,
                   outcomes[v].error.empty() ? fmt::format("exit {}", finished->exit_status)
                                             : outcomes[v].error,
                   done, queue.size(), pool.running(), failed, eta);
    }
    for (auto& o : outcomes)
        if (o.status == "running" || o.status == "pending") o.status = "interrupted";
    save_state();
    const int status = write_results(cf, variants, outcomes, dir, log);
    if (pool.interrupted()) {
        fmt::print(log, "campaign: interrupted; continue with: grainlab campaign {} -o {} --resume\n",
                   cf.file.string(), dir.string());
        return 128 + pool.interrupted();
    }
    return status;
}

// The command line's --set values first in every variant, so that its factors' values are
// the ones the campaign varies; a key that a factor also sets would make the design a lie.
void add_fixed_overrides(std::vector<Variant>& variants, const std::vector<Factor>& factors,
                         const std::vector<io::ScenarioOverride>& fixed) {
    for (const io::ScenarioOverride& f : fixed)
        for (const Factor& factor : factors) {
            bool varied = factor.key == f.key_path;
            for (const Level& l : factor.levels)
                for (const io::ScenarioOverride& s : l.sets) varied = varied || s.key_path == f.key_path;
            if (varied)
                throw InputError(fmt::format("--set {}: the key is varied by factor '{}'; set it "
                                             "in the base scenario or drop the factor",
                                             f.text(), factor.name));
        }
    for (Variant& v : variants) v.overrides.insert(v.overrides.begin(), fixed.begin(), fixed.end());
}

}  // namespace

int campaign_command(const CampaignOptions& options, std::ostream& out, std::ostream& log) {
    return exit_status_of(log, [&]() -> int {
        CampaignFile cf = read_campaign(options.file);
        cf.scenario = fs::absolute(cf.scenario);
        std::vector<Variant> variants = make_variants(cf.design, cf.factors, options.file.string());
        add_fixed_overrides(variants, cf.factors, options.fixed);
        print_design(out, cf, variants);
        for (const io::ScenarioOverride& f : options.fixed)
            fmt::print(out, "every variant: --set {}\n", f.text());
        if (options.plan) return plan(cf, variants, out);
        if (options.collect) return collect(cf, variants, options.outdir, log);
        if (options.scheduler == "slurm") return submit_to_slurm(cf, variants, options, log);
        return run_campaign(cf, variants, options, log);
    });
}

}  // namespace grainlab::campaign
