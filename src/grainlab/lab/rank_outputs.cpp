#include "grainlab/lab/rank_outputs.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "grainlab/io/atomic_file.hpp"

namespace grainlab::lab {

namespace {
// A resumed run reads its summary, saved states and stage progress; the VTK files and the
// report it never reads.
void copy_readable_files(const std::filesystem::path& from, const std::filesystem::path& to) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(from, ec))
        if (entry.is_regular_file(ec))
            std::filesystem::copy_file(entry.path(), to / entry.path().filename(),
                                       std::filesystem::copy_options::overwrite_existing, ec);
}
constexpr const char* scratch_prefix = "grainlab-rank";

// A rank the launcher killed (when another failed) leaves its scratch folder behind: those of
// processes that are gone are removed as the next run starts.
void remove_abandoned_scratch(const std::filesystem::path& temp) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(temp, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(scratch_prefix, 0) != 0) continue;
        const std::size_t dash = name.rfind('-');
        if (dash == std::string::npos) continue;
        const std::string pid = name.substr(dash + 1);
        if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
        if (!std::filesystem::exists("/proc/" + pid, ec))
            std::filesystem::remove_all(entry.path(), ec);
    }
}
}  // namespace

RankOutputs::RankOutputs(const parallel::RankTeam& team, std::filesystem::path outdir,
                         bool resuming)
    : folder_(std::move(outdir)) {
    if (team.root()) {
        team.barrier();  // the others have copied what a resumed run reads
        return;
    }
    scratch_ = true;
    const std::filesystem::path real = folder_;
    const std::filesystem::path temp = std::filesystem::temp_directory_path();
    remove_abandoned_scratch(temp);
    folder_ =
        temp / (scratch_prefix + std::to_string(team.rank()) + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    if (resuming) copy_readable_files(real, folder_);
    io::AtomicFile::discard_all();
    std::fflush(stdout);
    std::fflush(stderr);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))
        std::clearerr(stdout);  // nothing to do: the messages are the first rank's anyway
    team.barrier();
}

RankOutputs::~RankOutputs() {
    if (!scratch_) return;
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
}

std::ostream& RankOutputs::log(std::ostream& log) const {
    if (!scratch_) return log;
    static std::ofstream nowhere("/dev/null");
    return nowhere;
}

}  // namespace grainlab::lab
