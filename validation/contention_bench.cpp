#include "validation/contention_bench.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "validation/median.hpp"
#include "validation/solver_process.hpp"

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

struct Case {
  std::string solver, label;
  std::vector<std::string> args;
};

// One row of the table: kRounds rounds of (one thread, default), medians and their ratio.
void print_comparison(const Case& c, const std::filesystem::path& bin_dir, const std::filesystem::path& out) {
  constexpr int kRounds = 3;
  const std::filesystem::path binary = bin_dir / (c.solver == "axisym" ? "bendcap-axisym" : "bendcap-3d");
  std::vector<double> one, all;
  Json choice;
  for (int round = 0; round < kRounds; ++round) {
    one.push_back(run_solver_process(binary, c.args, out, true).seconds);
    const SolverProcessRun run = run_solver_process(binary, c.args, out, false);
    all.push_back(run.seconds);
    choice = run.summary.at("thread_choice");
  }
  std::printf("%-7s %-13s %9.2fs %9.2fs %9.2f  %ld / %ld\n", c.solver.c_str(), c.label.c_str(), median(one), median(all),
              median(all) / median(one), choice.at("evaluations_with_one_thread").get<long>(),
              choice.at("evaluations_with_all_threads").get<long>());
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
