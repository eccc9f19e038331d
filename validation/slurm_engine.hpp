#pragma once
// Slurm as the engine of suites and studies (--engine slurm): the runs not yet complete go to one
// job array, a task per run, each task the solver's command line with --resume (so that a
// requeued or resubmitted task continues from its checkpoint), its log appended to
// OUT/runs/NAME.log; a second job, dependent on the array (afterany: whatever became of the
// tasks), runs the harness again with --collect, which reads the run folders and writes the
// report or the study table exactly as a local run does. Nothing waits: the harness submits and
// exits. Submitting the same command again submits only the runs that are not complete.
//
// Files under OUT/slurm/K/ for the K-th submission: task_I.sh (the I-th run's command line),
// array.sh (the array's script), slurm-JOB_TASK.out and collect-JOB.out (Slurm's own output of the
// jobs); OUT/slurm/jobs.txt has a line per submission: the array job, its tasks and runs, the
// collecting job. Submit again only after the earlier jobs have ended: a run still running refuses
// a second solver in its folder (its lock), and that task fails.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "validation/run_pool.hpp"

namespace bendcap::validation {

/// sbatch options passed through to both jobs (empty: Slurm's defaults).
struct SlurmOptions {
  std::string partition;   ///< --partition
  std::string time;        ///< --time, as sbatch takes it ("01:00:00", "2-00:00:00")
  int cpus_per_task = 1;   ///< --cpus-per-task of each run (and its OMP_NUM_THREADS)
  std::string sbatch = "sbatch";  ///< the program (searched in PATH)
};

struct SlurmSubmission {
  std::string array_job;     ///< job id of the array ("" when every run was complete)
  std::string collect_job;   ///< job id of the collecting job
  std::vector<std::string> submitted;  ///< the run folders submitted, task I the I-th
};

/// Submits the runs of `runs` (RunSpec, folder name under runner.runs_dir) whose summary.json does
/// not say "complete", and the collecting job running `collect_command`. Throws std::runtime_error
/// when sbatch fails (its message included).
SlurmSubmission submit_to_slurm(const std::vector<std::pair<RunSpec, std::string>>& runs, const RunnerOptions& runner,
                                const SlurmOptions& slurm, const std::vector<std::string>& collect_command,
                                const std::filesystem::path& out);

}  // namespace bendcap::validation
