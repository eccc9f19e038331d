#include "validation/viscosity_ratio_bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "validation/median.hpp"
#include "validation/solver_process.hpp"

namespace bendcap {

void viscosity_ratio_bench(const std::filesystem::path& bin_dir, const std::filesystem::path& source_dir, int last_level) {
  constexpr int kRounds = 3;
  const std::filesystem::path binary = bin_dir / "bendcap-3d";
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("bendcap_lambda_" + std::to_string(getpid()));
  std::printf("\n## Viscosity ratio: whole 3D runs of figure 6 (kappa_hat = 0.01, spectral), one thread; %d rounds, each a run\n"
              "## at lambda = 1 and one at lambda = 5: medians, and the ratio's median over the rounds (range)\n",
              kRounds);
  std::printf("%5s %6s %6s %11s %14s %10s\n", "level", "kt", "lambda", "evaluations", "ms/evaluation", "over l = 1");
  // Runs of a few seconds each: kt = 2 at level 2, 0.5 at level 3, 0.1 at level 4.
  for (auto [level, t_end] : {std::pair{2, "2.0"}, {3, "0.5"}, {4, "0.1"}}) {
    if (level > last_level) break;
    std::vector<double> ms[2], ratios;
    long evaluations[2];
    for (int round = 0; round < kRounds; ++round) {
      for (int i : {0, 1}) {
        const char* lambda = i == 0 ? "1.0" : "5.0";
        const std::vector<std::string> args = {
            (source_dir / "data" / "cases" / "paper" / "fig6_sphere_G0.05_lambda5.toml").string(),
            "--set", "discretization.bending_operator=spectral", "--set", "bending.modulus=0.2",
            "--set", "discretization.level=" + std::to_string(level), "--set", std::string("fluid.viscosity_ratio=") + lambda,
            "--set", std::string("time.t_end=") + t_end, "--set", std::string("output.every=") + t_end,
            "--set", "output.snapshots=[]"};
        const SolverProcessRun run = run_solver_process(binary, args, out, true);
        evaluations[i] = run.summary.at("velocity_evaluations").get<long>();
        ms[i].push_back(1e3 * run.summary.at("wall_seconds").get<double>() / double(evaluations[i]));
      }
      ratios.push_back(ms[1].back() / ms[0].back());
    }
    std::printf("%5d %6s %6.1f %11ld %14.2f\n", level, t_end, 1.0, evaluations[0], median(ms[0]));
    std::printf("%5d %6s %6.1f %11ld %14.2f %10.2f (%.2f-%.2f)\n", level, t_end, 5.0, evaluations[1], median(ms[1]),
                median(ratios), *std::min_element(ratios.begin(), ratios.end()),
                *std::max_element(ratios.begin(), ratios.end()));
    std::fflush(stdout);
  }
}

}  // namespace bendcap
