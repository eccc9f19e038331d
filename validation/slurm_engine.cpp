#include "validation/slurm_engine.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/output.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;
namespace {

/// The options both jobs take.
std::vector<std::string> common_options(const SlurmOptions& slurm) {
  std::vector<std::string> args;
  if (!slurm.partition.empty()) args.push_back("--partition=" + slurm.partition);
  if (!slurm.time.empty()) args.push_back("--time=" + slurm.time);
  return args;
}

/// Runs sbatch with `args` and returns the job id it prints (--parsable: "ID" or "ID;CLUSTER").
std::string sbatch(const SlurmOptions& slurm, std::vector<std::string> args, const fs::path& log) {
  args.insert(args.begin(), {slurm.sbatch, "--parsable"});
  const LoggedRun run = run_logged(args, log);
  std::ifstream in(log);
  std::string id;
  std::getline(in, id);
  if (run.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789;") != std::string::npos) {
    std::string command;
    for (const std::string& a : args) command += (command.empty() ? "" : " ") + shell_quote(a);
    throw std::runtime_error("sbatch failed (exit code " + std::to_string(run.exit_code) + "): " + command + "\n" +
                             run.log_tail);
  }
  return id.substr(0, id.find(';'));
}

}  // namespace

SlurmSubmission submit_to_slurm(const std::vector<std::pair<RunSpec, std::string>>& runs, const RunnerOptions& runner,
                                const SlurmOptions& slurm, const std::vector<std::string>& collect_command,
                                const fs::path& out) {
  // Submission K's scripts in OUT/slurm/K: a resubmission never rewrites those an earlier array still reads.
  int k = 1;
  while (fs::exists(out / "slurm" / std::to_string(k))) ++k;
  const fs::path dir = out / "slurm" / std::to_string(k);
  fs::create_directories(dir);
  SlurmSubmission s;
  for (const auto& [spec, name] : runs) {
    if (run_status(runner.runs_dir / name) == "complete") continue;
    const fs::path task = dir / ("task_" + std::to_string(s.submitted.size()) + ".sh");
    write_file_atomic(task, "#!/bin/sh\n# run " + name + "\nexport OMP_NUM_THREADS=" + std::to_string(slurm.cpus_per_task) +
                                "\nexec " + command_line(spec, runner.bin_dir, runner.runs_dir / name, true) + " >> " +
                                shell_quote((runner.runs_dir / (name + ".log")).string()) + " 2>&1\n");
    s.submitted.push_back(name);
  }
  std::vector<std::string> after;
  if (!s.submitted.empty()) {
    write_file_atomic(dir / "array.sh", "#!/bin/sh\n# task I runs task_I.sh beside this script\nexec /bin/sh " +
                                            shell_quote(dir.string()) + "/task_\"$SLURM_ARRAY_TASK_ID\".sh\n");
    std::vector<std::string> args = common_options(slurm);
    args.insert(args.end(), {"--array=0-" + std::to_string(s.submitted.size() - 1), "--job-name=bendcap-runs",
                             "--cpus-per-task=" + std::to_string(slurm.cpus_per_task), "--ntasks=1",
                             "--output=" + (dir / "slurm-%A_%a.out").string(), (dir / "array.sh").string()});
    s.array_job = sbatch(slurm, args, dir / "sbatch.log");
    after = {"--dependency=afterany:" + s.array_job};
  }
  std::string wrap;
  for (const std::string& a : collect_command) wrap += (wrap.empty() ? "" : " ") + shell_quote(a);
  std::vector<std::string> args = common_options(slurm);
  args.insert(args.end(), after.begin(), after.end());
  args.insert(args.end(), {"--job-name=bendcap-collect", "--ntasks=1", "--output=" + (dir / "collect-%j.out").string(),
                           "--wrap=" + wrap});
  s.collect_job = sbatch(slurm, args, dir / "sbatch.log");

  std::ofstream jobs(out / "slurm" / "jobs.txt", std::ios::app);
  jobs << "submission " << k << ": array " << (s.array_job.empty() ? "-" : s.array_job) << " tasks " << s.submitted.size() << ":";
  for (size_t i = 0; i < s.submitted.size(); ++i) jobs << " " << i << "=" << s.submitted[i];
  jobs << "; collect " << s.collect_job << "\n";
  return s;
}

}  // namespace bendcap::validation
