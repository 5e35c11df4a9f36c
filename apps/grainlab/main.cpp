// The grainlab command line: parses arguments and hands over to grainlab::lab.
//   grainlab run SCENARIO.toml -o OUTDIR [--threads N]
//                                          run all stages (exit 0, 2 bad input, 3 numerical,
//                                          74 output failed, 128 + signal when interrupted;
//                                          README, "Exit statuses and files"), then the report of
//                                          OUTDIR unless --no-report; --set KEY=VALUE (run,
//                                          check) overrides a value of the scenario file
//   grainlab run --resume OUTDIR           continue a run interrupted (Ctrl-C, SIGTERM) or killed
//   grainlab report FOLDER... [-o DIR]     figures and report.html (exit 0, 2 bad folder)
//   grainlab check SCENARIO.toml           validate only (exit 0 or 2)
//   grainlab campaign FILE.toml -o DIR     the variants of a designed campaign (--set as
//                                          for run, in every variant)
//                                          (--jobs N, --resume, --plan; exit 0, 4 when some
//                                          variants failed, 2 bad campaign file;
//                                          --scheduler slurm [--wait]: one Slurm job array,
//                                          --collect: gather what has finished)
//   grainlab calibrate FILE.toml -o DIR    fit parameters to targets (--jobs N, --resume;
//                                          report.html unless --no-report)
//   grainlab --version
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "grainlab/campaign/calibrate_command.hpp"
#include "grainlab/campaign/campaign_command.hpp"
#include "grainlab/core/errors.hpp"
#include "grainlab/engine/threads.hpp"
#include "grainlab/lab/commands.hpp"
#include "grainlab/lab/rank_outputs.hpp"
#include "grainlab/parallel/rank_team.hpp"
#include "grainlab/report/report_command.hpp"

namespace {

// What `campaign` and `calibrate` share: FILE, -o DIR (required unless --plan), --jobs N,
// --resume and --plan.
struct RunnerTargets {
    std::string& file;
    std::string& outdir;
    std::optional<int>& jobs;
    bool& resume;
    bool& plan;
};
struct RunnerHelp {
    const char *file_name, *file, *outdir, *jobs, *resume, *plan;
};

CLI::App* add_runner_command(CLI::App& app, const char* name, const char* description,
                             RunnerTargets to, RunnerHelp help) {
    CLI::App* command = app.add_subcommand(name, description);
    command->add_option(help.file_name, to.file, help.file)->required();
    command->add_option("-o,--output", to.outdir, help.outdir);
    command->add_option("--jobs", to.jobs, help.jobs)->check(CLI::Range(1, 1024));
    command->add_flag("--resume", to.resume, help.resume);
    command->add_flag("--plan", to.plan, help.plan);
    command->callback([&outdir = to.outdir, &plan = to.plan] {
        if (!plan && outdir.empty()) throw CLI::RequiredError("-o DIR (or --plan)");
    });
    return command;
}

// A run that ends well leaves the MPI job in order. A failure may be one rank's alone (a full
// disk is the first rank's, which alone writes): that rank then leaves at once, without the
// collective finish the others would never reach, and the launcher ends them (mpirun stops a
// job one of whose processes exits with a status other than 0).
int end_ranks(int status) {
    const auto& team = grainlab::parallel::RankTeam::world();
    if (status == 0 || team.alone()) {
        grainlab::parallel::RankTeam::finish();
        return status;
    }
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(status);
}

int command_line(int argc, char** argv) {
    const grainlab::parallel::RankTeam& team = grainlab::parallel::RankTeam::world();
    CLI::App app{"grainlab: a virtual soil laboratory (discrete element method)", "grainlab"};
    app.set_version_flag("--version", std::string("grainlab ") + GRAINLAB_VERSION);
    app.require_subcommand(1);

    std::string run_scenario, run_outdir, check_scenario, resume_outdir;
    CLI::App* run = app.add_subcommand("run", "run every stage of a scenario");
    auto* scenario_option = run->add_option("scenario", run_scenario, "scenario file (TOML)");
    auto* output_option = run->add_option("-o,--output", run_outdir, "output folder");
    auto* resume_option = run->add_option(
        "--resume", resume_outdir, "continue the interrupted run in this output folder");
    resume_option->excludes(scenario_option)->excludes(output_option);
    run->callback([&] {
        if (resume_outdir.empty() && (run_scenario.empty() || run_outdir.empty()))
            throw CLI::RequiredError("a scenario and -o OUTDIR (or --resume OUTDIR)");
    });
    std::vector<std::string> set_texts;
    run->add_option("--set", set_texts,
                    "KEY=VALUE: override a value of the scenario file (sample.gas.count=300)")
        ->excludes(resume_option);
    bool no_report = false;
    run->add_flag("--no-report", no_report, "do not write report.html and the figures");
    std::optional<int> run_threads;
    run->add_option("--threads", run_threads,
                    "threads (default: OMP_NUM_THREADS, else 1); results do not depend on it")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                // CLI's PositiveNumber names its range as 1 to the largest double.
                try {
                    std::size_t used = 0;
                    const int n = std::stoi(text, &used);
                    if (used == text.size() && n >= 1) return {};
                } catch (const std::exception&) {
                }
                return "expected a whole number of threads >= 1, found '" + text + "'";
            },
            "N >= 1"));
    CLI::App* check = app.add_subcommand("check", "validate a scenario without running it");
    check->add_option("scenario", check_scenario, "scenario file (TOML)")->required();
    check->add_option("--set", set_texts, "KEY=VALUE: override a value of the scenario file");
    std::vector<std::string> report_folders;
    std::string report_outdir;
    CLI::App* report = app.add_subcommand("report", "figures and report.html of run folders");
    report->add_option("folders", report_folders, "run folders (several: overlaid)")->required();
    report->add_option("-o,--output", report_outdir, "report folder (default: the one folder)");

    grainlab::campaign::CampaignOptions campaign_options;
    std::string campaign_file, campaign_outdir;
    CLI::App* campaign = add_runner_command(
        app, "campaign", "run the variants of a designed campaign (docs/campaigns.md)",
        {campaign_file, campaign_outdir, campaign_options.jobs, campaign_options.resume,
         campaign_options.plan},
        {"campaign", "campaign file (TOML)", "campaign folder", "runs at a time (default: cores / threads)",
         "keep the complete variants, resume or rerun the others",
         "print the design and check every variant, without running"});
    campaign->add_option("--set", set_texts,
                         "KEY=VALUE: set a value of the base scenario in every variant");
    bool campaign_no_report = false;
    campaign->add_flag("--no-report", campaign_no_report,
                       "do not write the campaign's report.html and figures");
    CLI::Option* scheduler = campaign->add_option(
        "--scheduler", campaign_options.scheduler,
        "local (a process pool, the default) or slurm (one job array)");
    scheduler->check(CLI::IsMember({"local", "slurm"}));
    campaign->add_flag("--wait", campaign_options.wait,
                       "with --scheduler slurm: wait for the array to end, then collect")
        ->needs(scheduler);
    campaign->add_flag("--collect", campaign_options.collect,
                       "gather what the variants' folders hold now (a Slurm campaign)")
        ->excludes("--plan");

    grainlab::campaign::CalibrateOptions calibrate_options;
    std::string calibrate_file, calibrate_outdir;
    CLI::App* calibrate = add_runner_command(
        app, "calibrate",
        "fit scenario parameters to target results or curves (docs/campaigns.md)",
        {calibrate_file, calibrate_outdir, calibrate_options.jobs, calibrate_options.resume,
         calibrate_options.plan},
        {"calibration", "calibration file (TOML)", "calibration folder",
         "runs at a time of the initial design (default: cores / threads)",
         "reuse the evaluations that completed, go on from there",
         "check the base scenario at each initial point, without running"});
    bool calibrate_no_report = false;
    calibrate->add_flag("--no-report", calibrate_no_report,
                        "do not write the calibration's report.html and figures");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int status = app.exit(e);  // prints help, version or the usage error
        return status == 0 ? 0 : grainlab::exit_input_error;
    }
    std::vector<grainlab::io::ScenarioOverride> overrides;
    try {
        for (const std::string& text : set_texts)
            overrides.push_back(grainlab::io::parse_override(text));
    } catch (const grainlab::InputError& e) {
        std::cerr << "grainlab: error: " << e.what() << "\n";
        return grainlab::exit_input_error;
    }
    if (*run) {
        grainlab::engine::set_thread_count(grainlab::engine::choose_thread_count(run_threads));
        const bool resuming = !resume_outdir.empty();
        const std::string outdir = resuming ? resume_outdir : run_outdir;
        int status = 0;
        {
            const grainlab::lab::RankOutputs outputs(team, outdir, resuming);
            std::ostream& log = outputs.log(std::cerr);
            status = resuming ? grainlab::lab::resume_command(outputs.folder(), log)
                              : grainlab::lab::run_command(run_scenario, outputs.folder(), log,
                                                           overrides);
            if (status == 0 && !no_report && outputs.writes())
                grainlab::report::report_after_run(outdir, std::cerr);
        }
        return status;
    }
    if (!team.alone()) {
        if (team.root())
            std::cerr << "grainlab: error: only `grainlab run` splits its work over MPI ranks; "
                         "run this command without mpirun (found "
                      << team.size() << " ranks)\n";
        return grainlab::exit_input_error;
    }
    if (*campaign) {
        campaign_options.file = campaign_file;
        campaign_options.outdir = campaign_outdir;
        campaign_options.fixed = overrides;
        const int status = grainlab::campaign::campaign_command(campaign_options, std::cout, std::cerr);
        const bool ran = status == 0 || status == grainlab::campaign::exit_some_variants_failed;
        // A job array only submitted has nothing to report yet.
        const bool submitted_only = campaign_options.scheduler == "slurm" &&
                                    !campaign_options.wait && !campaign_options.collect;
        if (ran && !campaign_options.plan && !campaign_no_report && !submitted_only)
            grainlab::report::report_after_run(campaign_outdir, std::cerr);
        return status;
    }
    if (*calibrate) {
        calibrate_options.file = calibrate_file;
        calibrate_options.outdir = calibrate_outdir;
        const int status = grainlab::campaign::calibrate_command(calibrate_options, std::cerr);
        if (status == 0 && !calibrate_options.plan && !calibrate_no_report)
            grainlab::report::report_after_run(calibrate_outdir, std::cerr);
        return status;
    }
    if (*report) {
        const std::vector<std::filesystem::path> folders(report_folders.begin(),
                                                         report_folders.end());
        return grainlab::report::report_command(folders, report_outdir, std::cerr);
    }
    return grainlab::lab::check_command(check_scenario, std::cout, std::cerr, overrides);
}

}  // namespace

int main(int argc, char** argv) {
    grainlab::engine::run_with_grainlab_wait_policy(argv);
    grainlab::parallel::RankTeam::start(argc, argv);
    // Help and version once, from the first rank.
    if (!grainlab::parallel::RankTeam::world().root() && !std::freopen("/dev/null", "w", stdout))
        return end_ranks(1);
    return end_ranks(command_line(argc, argv));
}
