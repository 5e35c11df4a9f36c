#pragma once
// The runs of a campaign as independent processes (a crash or blow-up of one never stops
// the others): each started with its arguments (no shell), its stdout and stderr into a log
// file, at most `jobs` at a time by the caller. Ctrl-C or SIGTERM to the campaign is passed
// on to every run (each then stops at the end of a step and can be resumed), and the
// campaign learns of it through interrupted().
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::campaign {

struct Finished {
    std::string id;
    int exit_status = -1;  // the run's, 128 + signal when a signal ended it
};

class ProcessPool {
  public:
    ProcessPool();  // watches SIGINT and SIGTERM until destroyed
    ~ProcessPool();
    ProcessPool(const ProcessPool&) = delete;
    ProcessPool& operator=(const ProcessPool&) = delete;

    // Starts `arguments` (the program first) as run `id`; throws OutputError when the log
    // cannot be opened or the process cannot be started.
    void start(const std::string& id, const std::vector<std::string>& arguments,
               const std::filesystem::path& log);
    std::size_t running() const { return running_.size(); }
    // Waits for one run to end; empty when none is running. A signal to the campaign is
    // passed on to every run at once, and the waiting goes on.
    std::optional<Finished> wait_any();
    // Whether a SIGINT or SIGTERM reached the campaign, and which (0: none).
    int interrupted() const;

  private:
    void pass_on_signal();

    std::map<pid_t, std::string> running_;
    bool passed_on_ = false;
};

}  // namespace grainlab::campaign
