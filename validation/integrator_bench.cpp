#include "validation/integrator_bench.hpp"

#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "validation/solver_process.hpp"

namespace bendcap {

void integrator_bench(const std::filesystem::path& bin_dir, const std::filesystem::path& source_dir, int last_level) {
  // Each run's ratio is to the first run of its t_end at its level: rkc to t = 0.75, where the
  // three integrators meet the performance issue's accuracy check, and fixed ros2 steps to t = 3,
  // the relaxation to the sphere (rkc there: about 4 times its t = 0.75 cost at levels 3 and 4).
  struct Integration {
    const char* t_end;
    const char* label;
    std::vector<std::string> settings;
  };
  const std::vector<std::string> substeps = {"time.integrator=ros2", "time.tolerance=3e-4", "time.dt=0.25"};
  const Integration integrations[] = {
      {"0.75", "rkc dt = 0.025", {"time.integrator=rkc"}},
      {"0.75", "ros2 dt = 0.025", {"time.integrator=ros2"}},
      {"0.75", "ros2 tolerance 3e-4", substeps},
      {"3", "ros2 dt = 0.025", {"time.integrator=ros2"}},
      {"3", "ros2 tolerance 3e-4", substeps},
  };
  const std::filesystem::path binary = bin_dir / "bendcap-3d";
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("bendcap_integrators_" + std::to_string(getpid()));
  std::printf("\n## Time integrators: whole 3D runs of figure 2(a) (spectral mechanics), one thread\n");
  std::printf("%5s %5s  %-20s %11s %9s %10s %10s %12s\n", "level", "t", "integrator", "evaluations", "wall [s]",
              "over first", "a(t)", "a - a_first");
  for (int level = 2; level <= last_level; ++level) {
    std::string first_t_end;
    double first_seconds = 0.0, first_a = 0.0;
    for (const Integration& integration : integrations) {
      std::vector<std::string> args = {(source_dir / "data" / "cases" / "threed" / "fig2_spheroid.toml").string(),
                                       "--set", "discretization.level=" + std::to_string(level),
                                       "--set", std::string("time.t_end=") + integration.t_end,
                                       "--set", "output.every=0.25", "--set", "output.snapshots=[]",
                                       "--set", "output.vtk=false"};
      for (const std::string& s : integration.settings) args.insert(args.end(), {"--set", s});
      const SolverProcessRun run = run_solver_process(binary, args, out, true);
      const long evaluations = run.summary.at("velocity_evaluations").get<long>();
      const double seconds = run.summary.at("wall_seconds").get<double>();
      const double a = run.summary.at("final").at("a").get<double>();
      if (first_t_end != integration.t_end) first_t_end = integration.t_end, first_seconds = seconds, first_a = a;
      std::printf("%5d %5s  %-20s %11ld %9.2f %10.2f %10.6f %12.2e\n", level, integration.t_end, integration.label,
                  evaluations, seconds, seconds / first_seconds, a, a - first_a);
      std::fflush(stdout);
    }
  }
}

}  // namespace bendcap
