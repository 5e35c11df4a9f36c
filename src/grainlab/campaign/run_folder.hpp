#pragma once
// A run of a campaign or a calibration: an ordinary `grainlab run` child in its own folder,
// started from the binary that runs the campaign, and what its folder says afterwards.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grainlab/io/scenario_override.hpp"

namespace grainlab::campaign {

// The running grainlab binary (/proc/self/exe); throws OutputError when it cannot be found.
std::string grainlab_binary();

// `grainlab run SCENARIO -o RUN_DIR --set ... --no-report --threads T`.
std::vector<std::string> run_arguments(const std::string& binary,
                                       const std::filesystem::path& scenario,
                                       const std::filesystem::path& run_dir,
                                       const std::vector<io::ScenarioOverride>& overrides,
                                       int threads);
// `grainlab run --resume RUN_DIR --no-report --threads T`.
std::vector<std::string> resume_arguments(const std::string& binary,
                                          const std::filesystem::path& run_dir, int threads);

// The file's JSON, or null when it is missing or not JSON.
nlohmann::ordered_json read_json(const std::filesystem::path& file);

// Whether a run folder's summary ran `scenario` with exactly `overrides`.
bool summary_is_of(const nlohmann::ordered_json& summary, const std::filesystem::path& scenario,
                   const std::vector<io::ScenarioOverride>& overrides);

}  // namespace grainlab::campaign
