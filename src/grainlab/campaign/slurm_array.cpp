#include "grainlab/campaign/slurm_array.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/wait.h>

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

std::string task_script(const SlurmTask& task) {
    std::vector<std::string> quoted;
    for (const std::string& a : task.arguments) quoted.push_back(shell_quoted(a));
    const std::string command = fmt::format("{}", fmt::join(quoted, " "));
    const std::string dir = shell_quoted(task.run_dir.string());
    // The exit status is written last, through a temporary name, so that a collection never
    // reads half of it.
    return fmt::format(
        "#!/bin/bash\n"
        "cd {0} || exit 1\n"
        "rm -f exit_status\n"
        "{1} > run.log 2>&1\n"
        "status=$?\n"
        "echo $status > exit_status.partial && mv exit_status.partial exit_status\n"
        "exit $status\n",
        dir, command);
}

std::string array_script(const fs::path& slurm_dir, const std::string& job_name, std::size_t tasks,
                         int cpus_per_task, const SlurmResources& r) {
    std::string s = "#!/bin/bash\n";
    s += fmt::format("#SBATCH --job-name={}\n", job_name);
    s += fmt::format("#SBATCH --array=0-{}\n", tasks - 1);
    s += fmt::format("#SBATCH --cpus-per-task={}\n", cpus_per_task);
    s += fmt::format("#SBATCH --output={}\n", (slurm_dir / "task_%a.out").string());
    if (r.partition) s += fmt::format("#SBATCH --partition={}\n", *r.partition);
    if (r.time) s += fmt::format("#SBATCH --time={}\n", *r.time);
    if (r.memory) s += fmt::format("#SBATCH --mem={}\n", *r.memory);
    for (const std::string& o : r.options) s += fmt::format("#SBATCH {}\n", o);
    s += fmt::format("exec bash {}/task_${{SLURM_ARRAY_TASK_ID}}.sh\n",
                     shell_quoted(slurm_dir.string()));
    return s;
}

}  // namespace

std::string submit_job_array(const fs::path& campaign_dir, const std::string& job_name,
                             const std::vector<SlurmTask>& tasks, int cpus_per_task,
                             const SlurmResources& resources, bool wait) {
    const fs::path slurm_dir = fs::absolute(campaign_dir) / "slurm";
    std::error_code ec;
    fs::remove_all(slurm_dir, ec);
    fs::create_directories(slurm_dir, ec);
    if (ec) throw OutputError(fmt::format("{}: cannot create: {}", slurm_dir.string(), ec.message()));
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        fs::remove(tasks[k].run_dir / "exit_status", ec);
        io::write_file_atomically(slurm_dir / fmt::format("task_{}.sh", k), task_script(tasks[k]));
    }
    const fs::path script = slurm_dir / "array.sh";
    io::write_file_atomically(script, array_script(slurm_dir, job_name, tasks.size(),
                                                   cpus_per_task, resources));
    const std::string command = fmt::format("sbatch --parsable{} {} 2>&1", wait ? " --wait" : "",
                                            shell_quoted(script.string()));
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw InputError("--scheduler slurm: cannot run sbatch (is Slurm installed?)");
    std::string answer;
    char buffer[256];
    while (fgets(buffer, sizeof buffer, pipe)) answer += buffer;
    const int status = pclose(pipe);
    while (!answer.empty() && (answer.back() == '\n' || answer.back() == ' ')) answer.pop_back();
    const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // sbatch --parsable prints "<job id>[;cluster]"; with --wait it exits with the highest
    // task exit code, which the collection reads per task, so only a missing id is an error.
    const std::string id = answer.substr(0, answer.find_first_of(";\n"));
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos ||
        (exit_code != 0 && !wait))
        throw InputError(fmt::format(
            "--scheduler slurm: sbatch {} refused the job array (exit {}): {}", script.string(),
            exit_code, exit_code == 127 ? "sbatch not found: Slurm is not installed here" : answer));
    io::write_file_atomically(slurm_dir / "job_id", id + "\n");
    return id;
}

std::optional<int> task_exit_status(const fs::path& run_dir) {
    std::ifstream in(run_dir / "exit_status");
    int status = 0;
    if (!(in >> status)) return std::nullopt;
    return status;
}

}  // namespace grainlab::campaign
