#pragma once
// The main() shared by the solver binaries: command line, configuration, output directory, the
// time loop, summary.json, and the mapping of failures to exit codes
//   0 success, 2 bad input (configuration, command line, output directory), 3 numerical trouble,
//   1 anything else. Messages go to stderr without a stack trace.

#include <cstdio>
#include <exception>
#include <iostream>

#include "common/cli.hpp"
#include "common/config.hpp"
#include "common/output.hpp"
#include "common/time_loop.hpp"

namespace bendcap {

/// summary.json: the resolved configuration, derived groups, step counts, initial and final
/// diagnostics, wall time, version.
std::string run_summary_json(const RunParams& params, SolverKind solver, const TimeLoopReport& report);

/// Prints the resolved configuration and the derived groups (--dry-run).
void print_dry_run(const RunParams& params, SolverKind solver);

/// Runs a solver binary. make_model(params) builds the model for run_time_loop.
template <class MakeModel>
int solver_main(int argc, const char* const* argv, SolverKind solver, std::string_view program,
                std::string_view description, MakeModel&& make_model) {
  int exit_code = 0;
  const auto cli = parse_command_line(argc, argv, program, description, &exit_code);
  if (!cli) return exit_code;
  try {
    const RunParams params = load_config(cli->config, cli->overrides, solver);
    if (cli->dry_run) {
      print_dry_run(params, solver);
      return 0;
    }
    prepare_output_dir(cli->out, cli->overwrite);
    write_file_atomic(cli->out / "config.toml", to_toml(params));
    const auto model = make_model(params);
    const TimeLoopReport report = run_time_loop(model, params.time, params.output, cli->out, cli->quiet);
    write_file_atomic(cli->out / "summary.json", run_summary_json(params, solver, report));
    if (!cli->quiet) {
      std::printf("%s: %ld steps of dt = %.3g to t = %.4g in %.2f s\n", std::string(program).c_str(), report.steps,
                  report.dt, report.steps * report.dt, report.wall_seconds);
      std::printf("  a = %.6f  b = %.6f  D = %.6f  (initial D = %.6f), max volume change %.2e\n", report.final.a,
                  report.final.b, report.final.D, report.initial.D, report.max_volume_change);
      std::printf("  output: %s\n", cli->out.string().c_str());
    }
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const NumericalTrouble& e) {
    std::cerr << "numerical trouble: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace bendcap
