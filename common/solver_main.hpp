#pragma once
// The main() shared by the solver binaries: command line, configuration (or a checkpoint to
// continue), output directory, the time loop, summary.json, and the mapping of outcomes to exit
// codes
//   0 success, 2 bad input (configuration, command line, output directory, checkpoint),
//   3 numerical trouble, 130 interrupted by SIGINT/SIGTERM (after writing a checkpoint),
//   1 anything else. Messages go to stderr without a stack trace.
//
// --resume (common/resume.hpp) is decided before anything is written: a plain start, a start
// over an earlier attempt, a restart in place, or an exit (complete: 0, failed: 3, another run: 2).
//
// summary.json says how the run stands: "status" is "running" from the start, then
// "complete", "interrupted" or "failed"; a file still saying "running" is a run that is going
// on or was killed without a chance to write (SIGKILL, power loss).

#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>

#include "common/checkpoint.hpp"
#include "common/cli.hpp"
#include "common/config.hpp"
#include "common/heap_tuning.hpp"
#include "common/interrupt.hpp"
#include "common/output.hpp"
#include "common/resume.hpp"
#include "common/thread_governor.hpp"
#include "common/time_loop.hpp"

namespace bendcap {

/// The exit code of a run stopped by SIGINT or SIGTERM (128 + SIGINT, the shell's code for Ctrl-C).
inline constexpr int kInterruptedExitCode = 130;

/// summary.json of a finished invocation: status, the resolved configuration, derived groups,
/// step counts, initial and final diagnostics, wall time, version, the checkpoint written, and
/// for a failed run the diagnosis.
/// `config` is to_json of the solver's parameters.
std::string run_summary_json(const RunParams& params, SolverKind solver, const Json& config, const TimeLoopReport& report);

/// summary.json while running (or after an error outside the time loop: status "failed" and the
/// message).
std::string provisional_summary_json(const RunParams& params, SolverKind solver, const Json& config,
                                     std::string_view status, std::string_view error = {});

/// Prints the resolved configuration (config_toml: to_toml of the solver's parameters) and the
/// derived groups (--dry-run).
void print_dry_run(const RunParams& params, SolverKind solver, const std::string& config_toml);

/// CheckpointError unless the checkpoint was written by `solver`.
void require_checkpoint_of(const RunCheckpoint& checkpoint, SolverKind solver, const std::string& file);

/// CheckpointError unless a run can continue the checkpoint bit for bit with the parameters
/// `now` (`differences`: from the checkpoint's configuration to now's): a changed mesh, physics,
/// integrator or step, or a t_end before the checkpoint.
void require_continuable(const RunCheckpoint& checkpoint, const std::string& file,
                         const std::vector<ConfigDifference>& differences, const RunParams& now);

/// The parameters of a restart, checked against the checkpoint: from CONFIG if given, else from
/// the checkpoint's own configuration, with the overrides applied.
template <SolverParams P>
P restart_params(const CommandLine& cli, const RunCheckpoint& checkpoint) {
  const std::string file = cli.restart.string();
  require_checkpoint_of(checkpoint, P::solver, file);
  const P saved = parse_saved_config<P>(checkpoint.config_toml, file + " (its configuration)");
  const P now = cli.config.empty() ? parse_saved_config<P>(checkpoint.config_toml, file, cli.overrides)
                                   : load_config<P>(cli.config, cli.overrides);
  require_continuable(checkpoint, file, config_differences(saved, now), now);
  return now;
}

/// Before a run writes into DIR: removes what an earlier run left there that this one would not
/// overwrite and that could pass for its output (summary.json, the last good state; unless the
/// run continues its own checkpoint in DIR, also checkpoint.bin, timeseries.csv and the snapshots,
/// which then belong to another run).
void remove_stale_outputs(const std::filesystem::path& dir, bool continues_in_place);

/// Prints how the run ended (quiet: only problems) and returns the exit code.
int report_outcome(const TimeLoopReport& report, std::string_view program, const std::filesystem::path& out,
                   bool quiet);

/// Prints that a signal stopped the model's setup, before the first step, and returns the exit code.
int report_interrupted_setup(std::string_view program, bool restart);

/// Runs a solver binary whose parameters are P. make_model(params) builds the model for run_time_loop.
template <SolverParams P, class MakeModel>
int solver_main(int argc, const char* const* argv, std::string_view program, std::string_view description,
                MakeModel&& make_model) {
  constexpr SolverKind solver = P::solver;
  keep_freed_memory();
  int exit_code = 0;
  auto cli = parse_command_line(argc, argv, program, description, &exit_code);
  if (!cli) return exit_code;
  std::optional<P> running;  // set once summary.json says "running"
  std::optional<OutputDirLock> lock;  // the output directory is this run's until it returns
  try {
    if (cli->resume) {  // becomes a plain start, a start over it, or a --restart in place
      const ResumePlan plan = plan_resume(cli->out, load_config<P>(cli->config, cli->overrides));
      switch (plan.action) {
        case ResumePlan::Action::complete:
          if (!cli->quiet) std::printf("%s: %s; nothing to do\n", std::string(program).c_str(), plan.why.c_str());
          return 0;
        case ResumePlan::Action::failed:
          std::fprintf(stderr, "%s: %s; not rerun\n", std::string(program).c_str(), plan.why.c_str());
          return 3;
        case ResumePlan::Action::continue_checkpoint:
          cli->restart = plan.checkpoint;
          break;
        case ResumePlan::Action::start_over:
          cli->overwrite = true;
          break;
        case ResumePlan::Action::start:
          break;
      }
    }
    std::optional<RunCheckpoint> resume;
    if (!cli->restart.empty()) resume = read_checkpoint(cli->restart);
    const P params = resume ? restart_params<P>(*cli, *resume) : load_config<P>(cli->config, cli->overrides);
    if (cli->dry_run) {
      print_dry_run(params, solver, to_toml(params));
      return 0;
    }
    // A restart may continue in the checkpoint's own directory without --overwrite.
    std::error_code ec;
    const bool same_dir = resume && std::filesystem::equivalent(cli->out, std::filesystem::absolute(cli->restart).parent_path(), ec);
    lock.emplace(prepare_output_dir(cli->out, cli->overwrite || same_dir));
    remove_stale_outputs(cli->out, same_dir);
    install_interrupt_handlers();  // a model's setup (level 5: minutes) stops at its safe points too
    auto model = [&] {
      const OneThreadSetup one_thread;  // until the time loop's governor chooses
      return make_model(params);
    }();
    if (resume) {
      if (resume->state.size() != model.initial_state().size()) {
        throw CheckpointError(cli->restart.string() + ": its state has " + std::to_string(resume->state.size()) +
                              " entries, this model " + std::to_string(model.initial_state().size()));
      }
      model.restore_history(resume->history);
    }
    write_file_atomic(cli->out / "config.toml", to_toml(params));
    write_file_atomic(cli->out / "summary.json", provisional_summary_json(params, solver, to_json(params), "running"));
    running = params;
    TimeLoopSetup setup{cli->out, cli->quiet, solver, to_toml(params), resume ? &*resume : nullptr, cli->progress_every};
    setup.resolution_key = P::resolution_key;
    const TimeLoopReport report = run_time_loop(model, params, setup);
    write_file_atomic(cli->out / "summary.json", run_summary_json(params, solver, to_json(params), report));
    return report_outcome(report, program, cli->out, cli->quiet);
  } catch (const Interrupted&) {  // in the model's setup (the time loop handles its own)
    return report_interrupted_setup(program, !cli->restart.empty());
  } catch (const std::exception& e) {
    const bool user_error = dynamic_cast<const ConfigError*>(&e) || dynamic_cast<const OutputError*>(&e) ||
                            dynamic_cast<const CheckpointError*>(&e);
    std::cerr << "error: " << e.what() << '\n';
    if (running) {  // never leave a summary that says "running" behind
      try {
        write_file_atomic(cli->out / "summary.json",
                          provisional_summary_json(*running, solver, to_json(*running), "failed", e.what()));
      } catch (const std::exception&) {
        // the error above is the one to report
      }
    }
    return user_error ? 2 : 1;
  }
}

}  // namespace bendcap
