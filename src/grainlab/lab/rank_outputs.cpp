#include "grainlab/lab/rank_outputs.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "grainlab/core/errors.hpp"
#include "grainlab/io/atomic_file.hpp"

namespace grainlab::lab {

namespace {
constexpr const char* scratch_prefix = "grainlab-rank-";

// A resumed run reads its summary, saved states and stage progress; the VTK files and the
// report it never reads. A copy that fails (a full temporary folder) would let this rank
// resume from another state than the first: the whole run stops instead.
void copy_readable_files(const parallel::RankTeam& team, const std::filesystem::path& from,
                         const std::filesystem::path& to) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(from, ec)) {
        if (!entry.is_regular_file(ec)) continue;
        std::filesystem::copy_file(entry.path(), to / entry.path().filename(),
                                   std::filesystem::copy_options::overwrite_existing, ec);
        if (ec) {
            std::fprintf(stderr, "grainlab: error: rank %d: cannot copy %s to %s: %s\n",
                         team.rank(), entry.path().c_str(), to.c_str(), ec.message().c_str());
            parallel::RankTeam::abort_all(exit_output_error);
        }
    }
}

// This machine's name, in the scratch folders' names: a temporary folder shared between
// machines holds other machines' folders, which the clean-up leaves alone.
std::string host_name() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) return "host";
    return name;
}

// A rank the launcher killed (when another failed) leaves its scratch folder behind: this
// machine's whose processes are gone are removed as the next run starts.
void remove_abandoned_scratch(const std::filesystem::path& temp, const std::string& host) {
    std::error_code ec;
    const std::string mine = scratch_prefix + host + "-";
    for (const auto& entry : std::filesystem::directory_iterator(temp, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(mine, 0) != 0) continue;
        const std::size_t dash = name.rfind('-');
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
    const std::string host = host_name();
    remove_abandoned_scratch(temp, host);
    folder_ = temp / (scratch_prefix + host + "-" + std::to_string(team.rank()) + "-" +
                      std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    if (resuming) copy_readable_files(team, real, folder_);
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
