#include "validation/run_pool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/json.hpp"

extern char** environ;

namespace bendcap::validation {
namespace fs = std::filesystem;

namespace {

std::string binary_name(const std::string& solver) { return solver == "axisym" ? "bendcap-axisym" : "bendcap-3d"; }

std::vector<std::string> argv_of(const RunSpec& run, const fs::path& bin_dir, const fs::path& out, bool resume) {
  std::vector<std::string> a{(bin_dir / binary_name(run.solver)).string(), run.case_file.string()};
  for (const std::string& s : run.sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--out", out.string(), "--quiet", resume ? "--resume" : "--overwrite"});
  return a;
}

std::string tail_of(const fs::path& file, size_t lines) {
  std::ifstream in(file);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  std::string out;
  for (const std::string& l : last) out += l + "\n";
  return out;
}

using Clock = std::chrono::steady_clock;

/// Starts args[0] (searched in PATH when it has no '/') with the arguments args, stdout and stderr
/// to `log` (appended to, or replaced), no shell in between. The child's pid, or -1 when it could
/// not be started.
pid_t spawn_logged(const std::vector<std::string>& args, const fs::path& log, bool append = false) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

struct Running {
  std::string key;
  Clock::time_point start;
};

}  // namespace

LoggedRun run_logged(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = spawn_logged(args, log);
  if (pid < 0) return {-1, "could not start " + args[0]};
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return {-1, "lost the process of " + args[0]};
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return {code, code == 0 ? "" : tail_of(log, 8)};
}

std::string shell_quote(const std::string& s) {
  if (s.find_first_of(" \"'[]$*?;&|<>(){}\\") == std::string::npos && !s.empty()) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string run_status(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return "";
  try {
    const Json summary = Json::parse(in);
    return summary.is_object() ? summary.value("status", "") : "";
  } catch (const Json::exception&) {
    return "";
  }
}

RunOutcome outcome_of_folder(const RunSpec& spec, const std::string& dir_name, const RunnerOptions& opt) {
  RunOutcome o;
  o.dir = opt.runs_dir / dir_name;
  o.command = command_line(spec, opt.bin_dir, o.dir, opt.resume);
  o.log = opt.resume ? opt.runs_dir / (dir_name + ".log") : o.dir / "solver.log";
  const std::string status = run_status(o.dir);
  o.exit_code = status == "complete" ? 0 : status == "failed" ? 3 : status == "interrupted" ? 130 : -1;
  if (o.exit_code != 0)
    o.log_tail = "summary.json says " + (status.empty() ? std::string("nothing (no run)") : "\"" + status + "\"") + "\n" +
                 tail_of(o.log, 8);
  return o;
}

std::string command_line(const RunSpec& run, const fs::path& bin_dir, const fs::path& out, bool resume) {
  std::string cmd;
  for (const std::string& a : argv_of(run, bin_dir, out, resume)) cmd += (cmd.empty() ? "" : " ") + shell_quote(a);
  return cmd;
}

std::vector<std::pair<RunSpec, std::string>> distinct_runs(const std::vector<Check>& checks) {
  std::vector<std::pair<RunSpec, std::string>> out;
  std::set<std::string> keys;
  for (const Check& c : checks)
    for (const RunSpec& r : c.runs)
      if (keys.insert(r.key()).second) out.emplace_back(r, c.name + "-" + r.label);
  return out;
}

std::map<std::string, RunOutcome> run_all(const std::vector<std::pair<RunSpec, std::string>>& runs,
                                          const RunnerOptions& opt) {
  setenv("OMP_NUM_THREADS", "1", 0);  // overwrite = 0: a caller's choice wins
  std::map<std::string, RunOutcome> outcomes;
  std::map<pid_t, Running> running;
  size_t next = 0;
  const auto start_one = [&](const RunSpec& spec, const std::string& dir_name) {
    RunOutcome& o = outcomes[spec.key()];
    o.dir = opt.runs_dir / dir_name;
    o.command = command_line(spec, opt.bin_dir, o.dir, opt.resume);
    // --resume takes only an empty folder or a bendcap run's: the log of every attempt goes beside it.
    o.log = opt.resume ? opt.runs_dir / (dir_name + ".log") : o.dir / "solver.log";
    if (!opt.resume) fs::create_directories(o.dir);
    const std::vector<std::string> args = argv_of(spec, opt.bin_dir, o.dir, opt.resume);
    const pid_t pid = spawn_logged(args, o.log, opt.resume);
    if (pid < 0) {
      o.exit_code = -1;
      o.log_tail = "could not start " + args[0];
      if (opt.verbose) std::printf("  [fail] %s: could not start %s\n", dir_name.c_str(), args[0].c_str());
      return;
    }
    running[pid] = {spec.key(), Clock::now()};
    if (opt.verbose) std::printf("  [run ] %s\n", dir_name.c_str()), std::fflush(stdout);
  };
  while (next < runs.size() || !running.empty()) {
    while (next < runs.size() && static_cast<int>(running.size()) < std::max(1, opt.jobs)) {
      start_one(runs[next].first, runs[next].second);
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, 0, &usage);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    RunOutcome& o = outcomes[it->second.key];
    o.wall_seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    o.cpu_seconds = usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec + usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec;
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (o.exit_code != 0) o.log_tail = tail_of(o.log, 8);
    if (opt.verbose)
      std::printf("  [%s] %s (%.1f s wall, %.1f s CPU)\n", o.exit_code == 0 ? "done" : "FAIL",
                  o.dir.filename().string().c_str(), o.wall_seconds, o.cpu_seconds),
          std::fflush(stdout);
    running.erase(it);
  }
  return outcomes;
}

}  // namespace bendcap::validation
