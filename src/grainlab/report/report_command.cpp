#include "grainlab/report/report_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "grainlab/core/child_signals.hpp"

// The script in the source tree (build-tree runs) and its place under an install prefix.
#ifndef GRAINLAB_REPORT_SCRIPT_SOURCE
#define GRAINLAB_REPORT_SCRIPT_SOURCE ""
#endif
#ifndef GRAINLAB_REPORT_SCRIPT_INSTALLED
#define GRAINLAB_REPORT_SCRIPT_INSTALLED "share/grainlab/report.py"
#endif
// Debian's python3-matplotlib belongs to this interpreter, not necessarily to the first
// python3 on PATH.
#ifndef GRAINLAB_PYTHON
#define GRAINLAB_PYTHON "/usr/bin/python3"
#endif

extern char** environ;

namespace grainlab::report {
namespace {

namespace fs = std::filesystem;

constexpr int exit_no_matplotlib = 4;

// Installed next to the binary (PREFIX/bin/grainlab -> PREFIX/share/grainlab/report.py)
// first, then the source tree the binary was built from.
fs::path find_script() {
    std::error_code ec;
    const fs::path binary = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed =
            binary.parent_path().parent_path() / GRAINLAB_REPORT_SCRIPT_INSTALLED;
        if (fs::is_regular_file(installed, ec)) return installed;
    }
    const fs::path source = GRAINLAB_REPORT_SCRIPT_SOURCE;
    if (!source.empty() && fs::is_regular_file(source, ec)) return source;
    return {};
}

// Runs the program with these arguments (no shell: paths need no quoting); its exit status,
// or -1 when it could not be started or did not exit normally. While it runs, Ctrl-C and
// SIGTERM are the child's to handle (it removes what it had not finished and exits 130 or
// 143): this process ignores them and returns that status, the child starting with their
// default actions.
int spawn_and_wait(const std::vector<std::string>& arguments) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const DefaultSignalsInChild attributes;
    struct sigaction ignore {}, old_int {}, old_term {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGINT, &ignore, &old_int);
    sigaction(SIGTERM, &ignore, &old_term);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], nullptr, attributes.get(), argv.data(), environ);
    int raw = 0;
    bool waited = spawned == 0;
    while (waited && waitpid(pid, &raw, 0) < 0)
        if (errno != EINTR) waited = false;
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    if (!waited) return -1;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace

int report_command(const std::vector<fs::path>& folders, const fs::path& outdir,
                   std::ostream& log) {
    const fs::path script = find_script();
    if (script.empty()) {
        fmt::print(log,
                   "grainlab: error: the report script is not installed (looked for {} "
                   "next to the binary and in {})\n",
                   GRAINLAB_REPORT_SCRIPT_INSTALLED, GRAINLAB_REPORT_SCRIPT_SOURCE);
        return 1;
    }
    std::vector<std::string> arguments{GRAINLAB_PYTHON, script.string()};
    for (const fs::path& f : folders) arguments.push_back(f.string());
    if (!outdir.empty()) arguments.insert(arguments.end(), {"-o", outdir.string()});
    log.flush();
    const int status = spawn_and_wait(arguments);
    if (status < 0) {
        fmt::print(log, "grainlab: error: could not run {} {}\n", GRAINLAB_PYTHON, script.string());
        return 1;
    }
    return status;
}

void report_after_run(const fs::path& outdir, std::ostream& log) {
    const int status = report_command({outdir}, {}, log);
    if (status == exit_no_matplotlib)
        fmt::print(log,
                   "grainlab: no report (matplotlib is not installed); the results are "
                   "complete\n");
    else if (status != 0)
        fmt::print(log,
                   "grainlab: warning: the report failed (status {}); the results are "
                   "complete, retry with: grainlab report {}\n",
                   status, outdir.string());
}

}  // namespace grainlab::report
