#pragma once
// Runs the solver binaries as subprocesses through their documented command line
//   bendcap-axisym|bendcap-3d CASE [--set k=v]... --out DIR --quiet --overwrite (or --resume)
// with at most `jobs` at a time. Identical runs (same solver, case and overrides) requested by
// several checks are run once. stdout and stderr of each run go to DIR/solver.log (with --resume
// appended to DIR.log beside it, which keeps every attempt's).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "validation/suite.hpp"

namespace bendcap::validation {

/// A finished (or failed) solver run.
struct RunOutcome {
  std::filesystem::path dir;          ///< its output directory
  std::string command;                ///< the command line, shell-quoted
  int exit_code = -1;                 ///< the solver's exit status (-1: could not start, killed)
  double wall_seconds = 0;            ///< measured by the harness
  double cpu_seconds = 0;             ///< user + system time of the process (wait4)
  std::string log_tail;               ///< the last lines of its log (for failures)
  std::filesystem::path log;          ///< its stdout and stderr
};

/// Where the binaries are and how they run.
struct RunnerOptions {
  std::filesystem::path bin_dir;      ///< holds bendcap-axisym and bendcap-3d
  std::filesystem::path runs_dir;     ///< OUT/runs: one subdirectory per run
  int jobs = 1;                       ///< concurrent solver processes
  bool verbose = true;                ///< print one line per run started and finished
  /// Start each run with --resume instead of --overwrite: a complete run is left as it is, an
  /// unfinished one continues from its checkpoint (studies).
  bool resume = false;
};

/// The distinct runs of the checks, each with the directory name it will get
/// ("CHECK-LABEL" of the first check that needs it).
std::vector<std::pair<RunSpec, std::string>> distinct_runs(const std::vector<Check>& checks);

/// Runs them all; the map is keyed by RunSpec::key(). Sets OMP_NUM_THREADS=1 for the children
/// unless it is set already.
std::map<std::string, RunOutcome> run_all(const std::vector<std::pair<RunSpec, std::string>>& runs,
                                          const RunnerOptions& opt);

/// A child process run to its end by run_logged.
struct LoggedRun {
  int exit_code = -1;     ///< its exit status (-1: could not start, or killed)
  std::string log_tail;   ///< the last lines of its log when it failed, or why it did not start
};

/// Runs args[0] (searched in PATH when it has no '/') with the arguments args, its stdout and
/// stderr to `log`, through posix_spawn (no shell: any character in an argument is safe), and
/// waits for it. The one way the harness starts a child, as run_all does for the solvers.
LoggedRun run_logged(const std::vector<std::string>& args, const std::filesystem::path& log);

/// What a run folder's summary.json says of the run ("complete", "failed", "interrupted",
/// "running"), "" when there is none.
std::string run_status(const std::filesystem::path& dir);

/// The outcome of a run that something else ran into opt.runs_dir / dir_name (--collect): its exit
/// code from its summary.json's status (complete 0, failed 3, interrupted 130, else -1), no times.
RunOutcome outcome_of_folder(const RunSpec& spec, const std::string& dir_name, const RunnerOptions& opt);

/// s quoted for a POSIX shell where it needs it.
std::string shell_quote(const std::string& s);

/// The command line of one run (for the report and golden headers).
std::string command_line(const RunSpec& run, const std::filesystem::path& bin_dir, const std::filesystem::path& out,
                         bool resume = false);

}  // namespace bendcap::validation
