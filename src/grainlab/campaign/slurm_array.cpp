#include "grainlab/campaign/slurm_array.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "grainlab/core/errors.hpp"
#include "grainlab/io/atomic_file.hpp"

namespace grainlab::campaign {

namespace fs = std::filesystem;

std::string shell_quoted(const std::string& text) {
    std::string out(1, '\'');
    for (char c : text) {
        if (c == '\'')
            out.append("'\\''");
        else
            out.push_back(c);
    }
    out.push_back('\'');
    return out;
}

namespace {

struct CommandOutput {
    int exit_code = -1;
    std::string out;
};

// Runs a shell command line; its standard output and exit code (stderr goes to `err_file`).
CommandOutput run_command(const std::string& command, const fs::path& err_file) {
    const std::string line = fmt::format("{} 2>{}", command, shell_quoted(err_file.string()));
    CommandOutput result;
    FILE* pipe = popen(line.c_str(), "r");
    if (!pipe) return result;
    char buffer[256];
    while (fgets(buffer, sizeof buffer, pipe)) result.out += buffer;
    const int status = pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return text;
}

// One task: the variant's run with SIGTERM passed on (bash would otherwise die before it
// writes the status), then its exit status, through a temporary name so that a collection
// never reads half of it.
std::string task_lines(const SlurmTask& task) {
    std::vector<std::string> quoted;
    for (const std::string& a : task.arguments) quoted.push_back(shell_quoted(a));
    const std::string dir = shell_quoted(task.run_dir.string());
    return fmt::format(
        "    cd {0} || exit 1\n"
        "    rm -f exit_status\n"
        "    {1} > run.log 2>&1 &\n"
        "    run=$!\n"
        "    trap 'kill -TERM $run' TERM\n"
        "    wait $run; status=$?\n"
        "    [ $status -gt 128 ] && kill -0 $run 2>/dev/null && {{ wait $run; status=$?; }}\n"
        "    echo $status > exit_status.partial && mv exit_status.partial exit_status\n"
        "    exit $status\n",
        dir, fmt::join(quoted, " "));
}

std::string array_script(const std::string& job_name, const std::vector<SlurmTask>& tasks,
                         int cpus_per_task, const SlurmResources& r) {
    std::string s = "#!/bin/bash\n";
    s += fmt::format("#SBATCH --job-name={}\n", job_name);
    s += fmt::format("#SBATCH --array=0-{}\n", tasks.size() - 1);
    s += fmt::format("#SBATCH --cpus-per-task={}\n", cpus_per_task);
    if (r.partition) s += fmt::format("#SBATCH --partition={}\n", *r.partition);
    if (r.time) s += fmt::format("#SBATCH --time={}\n", *r.time);
    if (r.memory) s += fmt::format("#SBATCH --mem={}\n", *r.memory);
    for (const std::string& o : r.options) s += fmt::format("#SBATCH {}\n", o);
    s += "case \"$SLURM_ARRAY_TASK_ID\" in\n";
    for (std::size_t k = 0; k < tasks.size(); ++k)
        s += fmt::format("  {})\n{}    ;;\n", k, task_lines(tasks[k]));
    s += "esac\n";
    return s;
}

// A job name Slurm and the shell take as it is.
std::string plain_name(const std::string& name) {
    std::string out;
    for (char c : name) {
        const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
        out.push_back(plain ? c : '_');
    }
    return out;
}

// sbatch's --output pattern: a % of the folder's name written %%.
std::string output_pattern(const fs::path& slurm_dir) {
    std::string out;
    for (char c : slurm_dir.string()) out += c == '%' ? std::string("%%") : std::string(1, c);
    return out + "/task_%a.out";
}

}  // namespace

std::string submit_job_array(const fs::path& campaign_dir, const std::string& job_name,
                             const std::vector<SlurmTask>& tasks, int cpus_per_task,
                             const SlurmResources& resources) {
    const fs::path slurm_dir = fs::absolute(campaign_dir) / "slurm";
    std::error_code ec;
    fs::create_directories(slurm_dir, ec);
    if (ec)
        throw OutputError(fmt::format("{}: cannot create: {}", slurm_dir.string(), ec.message()));
    const fs::path job_file = slurm_dir / "job_id";
    const std::string previous = slurp(job_file);
    if (!previous.empty() && job_is_queued(previous).value_or(false))
        throw InputError(fmt::format(
            "{}: Slurm job {} of this campaign is still queued or running; wait for it, "
            "collect it with --collect, or cancel it (scancel {})",
            campaign_dir.string(), previous, previous));
    for (const SlurmTask& t : tasks) fs::remove(t.run_dir / "exit_status", ec);
    const fs::path script = slurm_dir / "array.sh";
    io::write_file_atomically(script, array_script(plain_name(job_name), tasks, cpus_per_task,
                                                   resources));
    const fs::path err = slurm_dir / "sbatch.err";
    const CommandOutput answer =
        run_command(fmt::format("sbatch --parsable --output={} {}",
                                shell_quoted(output_pattern(slurm_dir)),
                                shell_quoted(script.string())),
                    err);
    // sbatch --parsable prints "<job id>[;cluster]" on a line of its own.
    std::string id;
    std::istringstream lines(answer.out);
    for (std::string line; std::getline(lines, line);) {
        const std::string first = line.substr(0, line.find(';'));
        if (!first.empty() && first.find_first_not_of("0123456789") == std::string::npos)
            id = first;
    }
    if (answer.exit_code != 0 || id.empty()) {
        const std::string why =
            answer.exit_code == 127 ? "sbatch not found: Slurm is not installed here" : slurp(err);
        throw InputError(fmt::format(
            "--scheduler slurm: sbatch {} refused the job array (exit {}): {}", script.string(),
            answer.exit_code, why));
    }
    io::write_file_atomically(job_file, id + "\n");
    return id;
}

std::optional<bool> job_is_queued(const std::string& job_id) {
    // An unknown job (long finished) is an error for squeue: not queued either way.
    const CommandOutput q =
        run_command(fmt::format("squeue -h -r -j {} -o %i", shell_quoted(job_id)), "/dev/null");
    if (q.exit_code == 127 || q.exit_code < 0) return std::nullopt;
    return q.exit_code == 0 && q.out.find_first_not_of(" \n") != std::string::npos;
}

void wait_for_job(const std::string& job_id) {
    while (job_is_queued(job_id).value_or(false)) sleep(2);
}

std::optional<int> task_exit_status(const fs::path& run_dir) {
    std::ifstream in(run_dir / "exit_status");
    int status = 0;
    if (!(in >> status)) return std::nullopt;
    return status;
}

}  // namespace grainlab::campaign
