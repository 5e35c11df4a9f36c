#pragma once
// A campaign's variants as one Slurm job array (`grainlab campaign --scheduler slurm`): one
// array task per variant, each an ordinary `grainlab run` in the variant's folder, as the
// local process pool starts it. The campaign folder gets
//   slurm/array.sh     the sbatch script: #SBATCH --array=0-(n-1), --cpus-per-task = the
//                      campaign's threads, the [slurm] table's partition, time, memory and
//                      options; task k runs slurm/task_k.sh;
//   slurm/task_k.sh    cd to the variant's folder, run it (log in run.log), then write its
//                      exit status to exit_status, which is how the collection tells a
//                      finished run (exit_status present) from one still queued or running;
//   slurm/job_id       what sbatch answered.
// Slurm itself is not reimplemented: sbatch submits, the cluster schedules.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grainlab::campaign {

// The campaign file's [slurm] table: what each array task asks the scheduler for.
struct SlurmResources {
    std::optional<std::string> partition;
    std::optional<std::string> time;    // sbatch --time, e.g. "2:00:00"
    std::optional<std::string> memory;  // sbatch --mem, e.g. "2G"
    std::vector<std::string> options;   // further sbatch options, e.g. "--account=geo"
};

struct SlurmTask {
    std::filesystem::path run_dir;
    std::vector<std::string> arguments;  // the `grainlab run` command line
};

// Writes slurm/array.sh and slurm/task_k.sh under `campaign_dir` and submits the array with
// `sbatch --parsable` (and --wait when `wait`: sbatch returns when every task has ended).
// Returns the job id. Throws InputError when sbatch cannot be run or refuses the job.
std::string submit_job_array(const std::filesystem::path& campaign_dir,
                             const std::string& job_name, const std::vector<SlurmTask>& tasks,
                             int cpus_per_task, const SlurmResources& resources, bool wait);

// The exit status a task wrote in its run folder, or none while it has not finished.
std::optional<int> task_exit_status(const std::filesystem::path& run_dir);

// `text` quoted for a POSIX shell.
std::string shell_quoted(const std::string& text);

}  // namespace grainlab::campaign
