#include "validation/contention_bench.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/json.hpp"

extern char** environ;

namespace bendcap {
namespace {

// A child process that spins until it is killed: the other program on a shared machine.
class BusyCore {
 public:
  BusyCore() : pid_(fork()) {
    if (pid_ < 0) throw std::runtime_error("bendcap-bench: cannot fork the busy process");
    if (pid_ == 0) {
      volatile unsigned long spin = 0;
      for (;;) spin = spin + 1;
    }
  }
  ~BusyCore() {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  BusyCore(const BusyCore&) = delete;
  BusyCore& operator=(const BusyCore&) = delete;

 private:
  pid_t pid_;
};

struct Run {
  double seconds = 0.0;  // wall time of the whole process
  long with_one = 0, with_all = 0;
};

// One run of `binary` on `args` into the empty directory `out`, with OMP_NUM_THREADS=1 or without
// OMP_NUM_THREADS (the default count); its wall time and the thread governor's choices.
Run run_solver(const std::filesystem::path& binary, std::vector<std::string> args, const std::filesystem::path& out,
               bool one_thread) {
  std::filesystem::remove_all(out);
  args.insert(args.begin(), binary.string());
  for (const char* a : {"--out", out.c_str(), "--quiet"}) args.emplace_back(a);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e)
    if (std::string_view(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env_text.emplace_back(*e);
  if (one_thread) env_text.emplace_back("OMP_NUM_THREADS=1");
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bendcap-bench: cannot fork a solver");
  if (pid == 0) {
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Run run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("bendcap-bench: " + binary.string() + " failed (" + std::to_string(status) + ")");
  std::ifstream summary(out / "summary.json");
  const Json choice = Json::parse(summary).at("thread_choice");
  run.with_one = choice.at("evaluations_with_one_thread").get<long>();
  run.with_all = choice.at("evaluations_with_all_threads").get<long>();
  std::filesystem::remove_all(out);
  return run;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Case {
  std::string solver, label;
  std::vector<std::string> args;
};

// One row of the table: kRounds rounds of (one thread, default), medians and their ratio.
void print_comparison(const Case& c, const std::filesystem::path& bin_dir, const std::filesystem::path& out) {
  constexpr int kRounds = 3;
  const std::filesystem::path binary = bin_dir / (c.solver == "axisym" ? "bendcap-axisym" : "bendcap-3d");
  std::vector<double> one, all;
  Run last;
  for (int round = 0; round < kRounds; ++round) {
    one.push_back(run_solver(binary, c.args, out, true).seconds);
    last = run_solver(binary, c.args, out, false);
    all.push_back(last.seconds);
  }
  std::printf("%-7s %-13s %9.2fs %9.2fs %9.2f  %ld / %ld\n", c.solver.c_str(), c.label.c_str(), median(one), median(all),
              median(all) / median(one), last.with_one, last.with_all);
  std::fflush(stdout);
}

}  // namespace

void contention_bench(const std::filesystem::path& bin_dir, const std::filesystem::path& source_dir, int last_level,
                      bool busy_core) {
  const std::filesystem::path cases = source_dir / "data" / "cases";
  std::vector<Case> runs;
  // Runs of 2 to 20 s on one thread, each past the governor's warm-up (ThreadGovernor::kWarmupSeconds):
  // the near-sphere under bending of the contention issue, rkc dt = 1e-3:
  for (auto [elements, t_end] : {std::pair{32, "2.0"}, {64, "0.4"}, {128, "0.05"}, {256, "0.005"}})
    runs.push_back({"axisym", std::to_string(elements) + " elements",
                    {(cases / "axisym" / "bending_l2.toml").string(), "--set", "discretization.elements=" + std::to_string(elements),
                     "--set", "time.dt=0.001", "--set", std::string("time.t_end=") + t_end, "--set",
                     std::string("output.every=") + t_end}});
  // Figure 2(a), rkc dt = 0.025: 80 steps at level 2, 6 at level 3, 1 at level 4.
  for (auto [level, t_end] : {std::pair{2, "2.0"}, {3, "0.15"}, {4, "0.025"}}) {
    if (level > last_level) break;
    runs.push_back({"3d", "level " + std::to_string(level),
                    {(cases / "threed" / "fig2_spheroid.toml").string(), "--set", "discretization.level=" + std::to_string(level),
                     "--set", std::string("time.t_end=") + t_end, "--set", "output.every=0.025", "--set",
                     "output.snapshots=[]"}});
  }

  std::printf("\n## Contention: whole runs, default thread count against OMP_NUM_THREADS=1, %s\n",
              busy_core ? "one core kept busy by another process (--busy-core)" : "no other load started by the bench");
  std::printf("%-7s %-13s %10s %10s %9s  %s\n", "solver", "case", "1 thread", "default", "ratio",
              "default: evaluations with 1 / all threads (last round)");
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("bendcap_contention_" + std::to_string(getpid()));
  std::optional<BusyCore> busy;
  if (busy_core) busy.emplace();
  try {
    for (const Case& c : runs) print_comparison(c, bin_dir, out);
  } catch (...) {
    std::filesystem::remove_all(out);
    throw;
  }
}

}  // namespace bendcap
