#include "grainlab/campaign/process_pool.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "grainlab/core/child_signals.hpp"
#include "grainlab/core/errors.hpp"

extern char** environ;

namespace grainlab::campaign {
namespace {

volatile std::sig_atomic_t campaign_signal = 0;

extern "C" void note_campaign_signal(int signal_number) { campaign_signal = signal_number; }

struct sigaction previous_int {}, previous_term {};

}  // namespace

ProcessPool::ProcessPool() {
    campaign_signal = 0;
    struct sigaction note {};
    note.sa_handler = note_campaign_signal;
    sigemptyset(&note.sa_mask);
    note.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR, and the signal is passed on
    sigaction(SIGINT, &note, &previous_int);
    sigaction(SIGTERM, &note, &previous_term);
}

ProcessPool::~ProcessPool() {
    sigaction(SIGINT, &previous_int, nullptr);
    sigaction(SIGTERM, &previous_term, nullptr);
}

int ProcessPool::interrupted() const { return campaign_signal; }

void ProcessPool::start(const std::string& id, const std::vector<std::string>& arguments,
                        const std::filesystem::path& log) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    const DefaultSignalsInChild attributes;
    pid_t pid = 0;
    const int error = posix_spawn(&pid, argv[0], &files, attributes.get(), argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (error != 0)
        throw OutputError(fmt::format("cannot start run {} ({}): {}", id, arguments[0],
                                      std::strerror(error)));
    running_[pid] = id;
}

void ProcessPool::pass_on_signal() {
    if (passed_on_ || campaign_signal == 0) return;
    for (const auto& [pid, id] : running_) kill(pid, campaign_signal);
    passed_on_ = true;
}

std::optional<Finished> ProcessPool::wait_any() {
    while (!running_.empty()) {
        pass_on_signal();
        int raw = 0;
        const pid_t pid = waitpid(-1, &raw, 0);
        if (pid < 0) {
            if (errno == EINTR) continue;
            throw OutputError(fmt::format("waiting for the runs failed: {}", std::strerror(errno)));
        }
        const auto it = running_.find(pid);
        if (it == running_.end()) continue;
        Finished f{it->second, WIFEXITED(raw)     ? WEXITSTATUS(raw)
                               : WIFSIGNALED(raw) ? 128 + WTERMSIG(raw)
                                                  : -1};
        running_.erase(it);
        return f;
    }
    return std::nullopt;
}

}  // namespace grainlab::campaign
