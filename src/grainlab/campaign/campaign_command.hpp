#pragma once
// grainlab campaign CAMPAIGN.toml -o DIR [--jobs N] [--resume] [--plan] [--no-report]
//                                        [--set KEY=VALUE ...]
// Prints the design, then runs each variant as its own `grainlab run BASE -o DIR/runs/<id>
// --set ...` (log in DIR/runs/<id>/run.log), at most N at a time (default: the cores over
// each run's threads), with a progress line; writes DIR/campaign.json (design, factors,
// versions, each variant's overrides and status, kept current while the runs go on),
// DIR/results.csv (campaign/results_table.hpp) and, for a discrete design,
// DIR/main_effects.csv (campaign/main_effects.hpp). --plan validates every variant as
// `grainlab check` would, without running. --resume keeps the variants that completed with
// the same overrides, resumes the interrupted or killed ones and reruns the others. --set
// gives every variant the same value (a smaller sample for a trial of the whole design),
// before its factors' overrides; a key a factor varies is refused (exit 2). The
// command line then writes DIR/report.html (grainlab report on a campaign folder).
// Exit 0 when every variant completed, 4 when some did not (results.csv says which and
// why), 2 for an invalid campaign file or folder, 130/143 when interrupted.
// --scheduler slurm submits the variants to run (those --resume does not keep) as one Slurm
// job array (campaign/slurm_array.hpp) instead of the local pool and returns 0 once it is
// queued; with --wait it waits for the array and then collects. --collect gathers what the
// variants' folders hold now (finished, still queued or running) into campaign.json,
// results.csv and main_effects.csv: exit 0 when all completed, 4 otherwise.
#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "grainlab/io/scenario_override.hpp"

namespace grainlab::campaign {

inline constexpr int exit_some_variants_failed = 4;

struct CampaignOptions {
    std::filesystem::path file, outdir;
    std::optional<int> jobs;
    bool resume = false;
    bool plan = false;
    std::vector<io::ScenarioOverride> fixed;  // --set: the same in every variant
    std::string scheduler = "local";          // local | slurm
    bool wait = false;                        // --scheduler slurm: until the array has ended
    bool collect = false;
};

int campaign_command(const CampaignOptions& options, std::ostream& out, std::ostream& log);

}  // namespace grainlab::campaign
