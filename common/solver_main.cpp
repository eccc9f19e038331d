#include "common/solver_main.hpp"

#include <csignal>

#include <nlohmann/json.hpp>

#include "common/provenance.hpp"

namespace bendcap {
namespace {

namespace fs = std::filesystem;

Json diagnostics_json(const ShapeDiagnostics& d) {
  return {{"volume", d.volume}, {"area", d.area}, {"a", d.a}, {"b", d.b}, {"D", d.D}};
}

Json groups_json(const DerivedGroups& g) {
  return {{"G", g.capillary_G}, {"kappa_hat", g.kappa_hat}, {"lambda", g.lambda}, {"bending_time", g.bending_time}};
}

std::string_view status_name(RunStatus s) {
  switch (s) {
    case RunStatus::complete: return "complete";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::failed: return "failed";
  }
  return "failed";
}

std::string signal_name(int signal_number) {
  if (signal_number == SIGINT) return "SIGINT";
  if (signal_number == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal_number);
}

Json summary_head(const RunParams& params, SolverKind solver, const Json& config, std::string_view status) {
  return {{"status", status},
          {"version", version_string()},
          {"solver", name_of(solver)},
          {"config", config},
          {"derived", groups_json(derived_groups(params))},
          {"provenance", provenance_json(provenance())}};
}

}  // namespace

std::string run_summary_json(const RunParams& params, SolverKind solver, const Json& config, const TimeLoopReport& report) {
  Json summary = summary_head(params, solver, config, status_name(report.status));
  summary["steps"] = report.steps;
  summary["first_step"] = report.first_step;
  summary["last_step"] = report.last_step;
  summary["t"] = double(report.last_step) * report.dt;
  summary["dt"] = report.dt;
  summary["velocity_evaluations"] = report.evaluations;
  summary["substeps"] = {{"accepted", report.substeps}, {"rejected", report.rejected_substeps}};
  summary["wall_seconds"] = report.wall_seconds;
  summary["thread_choice"] = {{"threads", report.threads},
                              {"evaluations_with_one_thread", report.evaluations_with_one_thread},
                              {"evaluations_with_all_threads", report.evaluations_with_all_threads}};
  summary["initial"] = diagnostics_json(report.initial);
  summary["final"] = diagnostics_json(report.final);
  summary["max_volume_change"] = report.max_volume_change;
  summary["checkpoint"] = report.checkpoint.string();
  if (report.status == RunStatus::failed) summary["trouble"] = report.trouble;
  if (report.status == RunStatus::interrupted) summary["signal"] = signal_name(report.signal);
  return json_text(summary) + "\n";
}

std::string provisional_summary_json(const RunParams& params, SolverKind solver, const Json& config,
                                     std::string_view status, std::string_view error) {
  Json summary = summary_head(params, solver, config, status);
  if (!error.empty()) summary["error"] = error;
  return json_text(summary) + "\n";
}

void print_dry_run(const RunParams& params, SolverKind solver, const std::string& config_toml) {
  const DerivedGroups g = derived_groups(params);
  std::printf("# resolved configuration (%s)\n%s\n", std::string(name_of(solver)).c_str(), config_toml.c_str());
  std::printf("# derived groups: G = %.6g, kappa_hat = %.6g, lambda = %.6g, bending time mu a^3/kappa_B = %.6g\n",
              g.capillary_G, g.kappa_hat, g.lambda, g.bending_time);
  std::printf("# %ld steps of dt = %.6g to t_end = %.6g\n", step_count(params.time.t_end, params.time.dt),
              step_length(params.time), params.time.t_end);
}

void require_checkpoint_of(const RunCheckpoint& checkpoint, SolverKind solver, const std::string& file) {
  if (checkpoint.solver != solver) {
    throw CheckpointError(file + ": written by the " + std::string(name_of(checkpoint.solver)) + " solver, not " +
                          std::string(name_of(solver)));
  }
}

void require_continuable(const RunCheckpoint& checkpoint, const std::string& file,
                         const std::vector<ConfigDifference>& differences, const RunParams& now) {
  if (const std::vector<std::string> conflicts = restart_conflicts(differences); !conflicts.empty()) {
    std::string list;
    for (const std::string& c : conflicts) list += "\n  " + c;
    throw CheckpointError(file + ": the configuration differs from the checkpoint's in" + list +
                          "\n  a run continues only with the same physics, mesh, integrator and step; on a restart "
                          "only time.t_end, time.volume_change_limit and output.* may change");
  }
  // t_end / step_count is the step: a new t_end must keep it, bit for bit.
  if (const double dt = step_length(now.time); dt != checkpoint.dt) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  ": time.t_end = %.17g would make the step %.17g, the checkpoint's is %.17g; choose a t_end that "
                  "is a whole number of its steps",
                  now.time.t_end, dt, checkpoint.dt);
    throw CheckpointError(file + buf);
  }
  if (checkpoint.step > step_count(now.time.t_end, now.time.dt)) {
    throw CheckpointError(file + ": the checkpoint is at t = " + std::to_string(double(checkpoint.step) * checkpoint.dt) +
                          ", beyond time.t_end = " + std::to_string(now.time.t_end));
  }
}

void remove_stale_outputs(const fs::path& dir, bool continues_in_place) {
  std::error_code ec;  // a file that is not there is fine
  fs::remove(dir / "summary.json", ec);
  fs::remove(dir / "last_good_checkpoint.bin", ec);
  fs::remove_all(dir / "last_good", ec);
  if (continues_in_place) return;  // the rows, snapshots and checkpoint up to the restart are this run's
  fs::remove(dir / "checkpoint.bin", ec);
  fs::remove(dir / "timeseries.csv", ec);
  fs::remove(dir / "snapshots" / "capsule.pvd", ec);
  for (const char* prefix : {"meridian_t", "trace_z0_t", "loads_z0_t", "capsule_t"}) {
    for (const auto& entry : fs::directory_iterator(dir / "snapshots", ec)) {
      if (entry.path().filename().string().starts_with(prefix)) fs::remove(entry.path(), ec);
    }
  }
}

int report_interrupted_setup(std::string_view program, bool restart) {
  std::fprintf(stderr, "%s: interrupted by %s before the first step; nothing to keep%s\n", std::string(program).c_str(),
               signal_name(interrupt_signal()).c_str(), restart ? " (the checkpoint it started from is unchanged)" : "");
  return kInterruptedExitCode;
}

int report_outcome(const TimeLoopReport& report, std::string_view program, const fs::path& out, bool quiet) {
  const std::string name(program);
  switch (report.status) {
    case RunStatus::failed:
      std::fprintf(stderr, "numerical trouble: %s\n", report.trouble.c_str());
      return 3;
    case RunStatus::interrupted:
      std::fprintf(stderr,
                   "%s: interrupted by %s after step %ld (t = %.10g); outputs flushed, summary.json marked "
                   "interrupted\n  checkpoint: %s\n  continue with: %s --restart %s --out %s\n",
                   name.c_str(), signal_name(report.signal).c_str(), report.last_step,
                   double(report.last_step) * report.dt, report.checkpoint.string().c_str(), name.c_str(),
                   report.checkpoint.string().c_str(), out.string().c_str());
      return kInterruptedExitCode;
    case RunStatus::complete:
      break;
  }
  if (!quiet) {
    std::printf("%s: %ld steps of dt = %.3g to t = %.4g in %.2f s\n", name.c_str(), report.steps, report.dt,
                report.steps * report.dt, report.wall_seconds);
    std::printf("  a = %.6f  b = %.6f  D = %.6f  (initial D = %.6f), max volume change %.2e\n", report.final.a,
                report.final.b, report.final.D, report.initial.D, report.max_volume_change);
    std::printf("  output: %s\n", out.string().c_str());
  }
  return 0;
}

}  // namespace bendcap
