#pragma once
// A campaign's variants as one Slurm job array (`grainlab campaign --scheduler slurm`): one
// array task per variant, each an ordinary `grainlab run` in the variant's folder, as the
// local process pool starts it. The campaign folder gets
//   slurm/array.sh   the sbatch script, every task's command inside it (sbatch keeps a copy
//                    at submission, so a later submission cannot change what a queued task
//                    runs): #SBATCH --array=0-(n-1), --cpus-per-task = the campaign's
//                    threads, the [slurm] table's partition, time, memory and options. Task k
//                    runs its variant (log in run.log; SIGTERM from scancel or a time limit
//                    is passed on, so the run stops at the end of a step), then writes the
//                    exit status to exit_status in the run folder: that is how a collection
//                    tells a finished run from one still queued or running;
//   slurm/job_id     what sbatch answered; slurm/task_<k>.out, each task's own output.
// Slurm itself is not reimplemented: sbatch submits, the cluster schedules, squeue tells.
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

// Writes slurm/array.sh under `campaign_dir` and submits it with `sbatch --parsable`;
// returns the job id. Throws InputError when sbatch cannot be run or refuses the job.
std::string submit_job_array(const std::filesystem::path& campaign_dir,
                             const std::string& job_name, const std::vector<SlurmTask>& tasks,
                             int cpus_per_task, const SlurmResources& resources);

// Whether Slurm still lists any task of the job (pending or running): false once squeue no
// longer knows it, none when squeue cannot be run here.
std::optional<bool> job_is_queued(const std::string& job_id);

// Returns once no task of the job is queued or running, asking squeue every few seconds.
void wait_for_job(const std::string& job_id);

// The exit status a task wrote in its run folder, or none while it has not finished.
std::optional<int> task_exit_status(const std::filesystem::path& run_dir);

// `text` quoted for a POSIX shell.
std::string shell_quoted(const std::string& text);

}  // namespace grainlab::campaign
