#include "grainlab/campaign/run_folder.hpp"

#include <fstream>

#include "grainlab/core/errors.hpp"

namespace grainlab::campaign {

std::string grainlab_binary() {
    std::error_code ec;
    const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw OutputError("cannot find the grainlab binary (/proc/self/exe): " + ec.message());
    return binary.string();
}

std::vector<std::string> run_arguments(const std::string& binary,
                                       const std::filesystem::path& scenario,
                                       const std::filesystem::path& run_dir,
                                       const std::vector<io::ScenarioOverride>& overrides,
                                       int threads) {
    std::vector<std::string> args{binary, "run", scenario.string(), "-o", run_dir.string()};
    for (const auto& o : overrides) args.insert(args.end(), {"--set", o.text()});
    args.insert(args.end(), {"--no-report", "--threads", std::to_string(threads)});
    return args;
}

std::vector<std::string> resume_arguments(const std::string& binary,
                                          const std::filesystem::path& run_dir, int threads) {
    return {binary, "run", "--resume", run_dir.string(), "--no-report", "--threads",
            std::to_string(threads)};
}

nlohmann::ordered_json read_json(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) return nullptr;
    try {
        return nlohmann::ordered_json::parse(in);
    } catch (const std::exception&) {
        return nullptr;
    }
}

bool summary_is_of(const nlohmann::ordered_json& summary, const std::filesystem::path& scenario,
                   const std::vector<io::ScenarioOverride>& overrides) {
    if (!summary.is_object()) return false;
    nlohmann::ordered_json texts = nlohmann::ordered_json::array();
    for (const auto& o : overrides) texts.push_back(o.text());
    return summary.value("scenario_file", "") == scenario.string() &&
           summary.value("overrides", nlohmann::ordered_json::array()) == texts;
}

}  // namespace grainlab::campaign
