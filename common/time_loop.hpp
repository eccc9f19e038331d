#pragma once
// The time loop shared by both solvers: fixed steps of an explicit integrator from t = 0 (or from
// a checkpoint) to t_end, a timeseries row every output.every, shape snapshots at
// output.snapshots, checks of the state after every step, checkpoints, interruption by
// SIGINT/SIGTERM, a progress line on a terminal, and the thread count chosen by measurement
// (common/thread_governor.hpp), for any Model (common/model.hpp).
//
// Checks after every step, in this order (the first that fails stops the run, status failed):
// a step the integrator refused (rkc: more stages than TimeStepper::kMaxStages); a failed or
// refused velocity evaluation in any stage of the step (a linear solve that did not
// converge, a stage state the model refuses); a non-finite state; degenerate geometry; a volume
// change beyond time.volume_change_limit. The last good state (before the failed step)
// is then written as DIR/last_good_checkpoint.bin with its shape in DIR/last_good/.
//
// An interruption (SIGINT/SIGTERM) is noticed before each velocity evaluation and by the model's
// own safe points (stop_if_interrupted): the step in progress is abandoned, and the state, the
// integrator and the model history of the last whole step go into DIR/checkpoint.bin (status
// interrupted), so that a restart continues bit for bit as if never stopped.

#include <Eigen/Core>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/checkpoint.hpp"
#include "common/diagnostics.hpp"
#include "common/interrupt.hpp"
#include "common/model.hpp"
#include "common/output.hpp"
#include "common/parameters.hpp"
#include "common/state_checks.hpp"
#include "common/thread_governor.hpp"
#include "common/time_integrators.hpp"
#include "common/time_steps.hpp"

namespace bendcap {

enum class RunStatus { complete, interrupted, failed };

struct TimeLoopReport {
  RunStatus status = RunStatus::complete;
  long steps = 0;              ///< steps to reach t_end
  long first_step = 0;         ///< the step this invocation started from (a checkpoint's, or 0)
  long last_step = 0;          ///< the last whole step taken
  long evaluations = 0;        ///< velocity evaluations since t = 0
  double dt = 0.0;             ///< the step used: t_end / steps, at most time.dt
  double wall_seconds = 0.0;   ///< since t = 0, over every restart
  ShapeDiagnostics initial, final;
  double max_volume_change = 0.0;  ///< max |V(t)/V(0) - 1| over the steps
  Eigen::VectorXd final_state;
  std::string trouble;                ///< failed: what went wrong, where, and the likely cure
  std::filesystem::path checkpoint;   ///< the checkpoint written last (failed: the last good state)
  int signal = 0;                     ///< interrupted: the signal
  int threads = 1;                    ///< the OpenMP threads an evaluation may use
  long evaluations_with_one_thread = 0;  ///< of this invocation's evaluations (ThreadGovernor)
  long evaluations_with_all_threads = 0;
};

/// Where a time loop writes, and where it starts from.
struct TimeLoopSetup {
  std::filesystem::path out_dir;
  bool quiet = false;
  SolverKind solver = SolverKind::axisym;
  std::string config_toml;                    ///< to_toml of the parameters, stored in checkpoints
  const RunCheckpoint* resume = nullptr;      ///< continue this checkpoint instead of starting at t = 0
};

/// The message of a failed step: the step, the time, the check, the last good state, the cure.
std::string trouble_message(long step, double t, const std::string& check, long good_step, double dt,
                            const std::filesystem::path& good_checkpoint, const std::filesystem::path& good_shape);

/// The progress line: time, step, step size and rkc stages, D, and the estimated time left.
std::string progress_line(double t, double t_end, long step, long steps, double dt, int stages, double D,
                          double eta_seconds);

/// The progress line on a terminal's stderr, rewritten at most once a second and cleared at the end.
class ProgressDisplay {
 public:
  /// Shown only when `shown` (not --quiet) and stderr is a terminal; `first_step` is where this
  /// invocation starts, for the estimate of the time left.
  ProgressDisplay(bool shown, long first_step);
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;
  void update(double t, double t_end, long step, long steps, double dt, int stages, double D);

 private:
  bool shown_;
  long first_step_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// The first failed check of a state after a step, or "": a step the integrator refused (rkc: too
/// many stages), then a failed or refused evaluation (it explains a non-finite state that follows
/// from it), a non-finite entry, degenerate geometry (the volume is checked by the caller).
template <Model M>
std::string step_trouble(const M& model, const TimeStepper& stepper, const std::string& evaluation_trouble,
                         const Eigen::VectorXd& state) {
  if (!stepper.trouble().empty()) return stepper.trouble();
  if (!evaluation_trouble.empty()) return evaluation_trouble;
  if (const Eigen::Index i = first_non_finite(state); i >= 0)
    return "non-finite state: entry " + std::to_string(i) + " of the state vector is " + std::to_string(state[i]);
  return model.state_trouble(state);
}

template <Model M>
TimeLoopReport run_time_loop(const M& model, const RunParams& params, const TimeLoopSetup& setup) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const TimeParams& time = params.time;
  const OutputParams& output = params.output;
  const std::filesystem::path& out_dir = setup.out_dir;
  TimeLoopReport report;
  report.steps = step_count(time.t_end, time.dt);
  report.dt = step_length(time);
  const long steps = time.t_end > 0.0 ? report.steps : 0;
  const long every = steps_between(output.every, report.dt);
  const long checkpoint_every = output.checkpoint_every > 0.0 ? steps_between(output.checkpoint_every, report.dt) : 0;
  auto is_snapshot_step = [&](long step) {
    for (double ts : output.snapshots)  // 1e-12: a snapshot time written as t_end counts as t_end
      if (ts <= time.t_end + 1e-12 && snapshot_step(ts, report.dt) == step) return true;
    return false;
  };

  const std::filesystem::path series_path = out_dir / "timeseries.csv";
  const std::filesystem::path snapshot_dir = out_dir / "snapshots";
  std::filesystem::create_directories(snapshot_dir);
  std::optional<CsvWriter> series;
  TimeStepper stepper(time.integrator);
  Eigen::VectorXd state;
  double wall_before = 0.0;  // wall time of earlier invocations
  if (setup.resume) {
    series.emplace(series_path, model.timeseries_columns(), setup.resume->timeseries);
    state = setup.resume->state;
    stepper.restore(setup.resume->stepper);
    report.initial = setup.resume->initial;
    report.max_volume_change = setup.resume->max_volume_change;
    report.first_step = setup.resume->step;
    wall_before = setup.resume->wall_seconds;
  } else {
    series.emplace(series_path, model.timeseries_columns());
    state = model.initial_state();
    report.initial = model.diagnostics(state);
  }

  auto record = [&](long step) {  // the outputs of a whole step: written whole
    const InterruptsDeferred deferred;
    const double t = step * report.dt;
    if (step % every == 0 || step == steps) series->row(model.timeseries_row(t, state));
    if (is_snapshot_step(step)) model.write_snapshot(snapshot_dir, t, state);
  };
  auto wall = [&] { return wall_before + std::chrono::duration<double>(clock::now() - start).count(); };
  // A checkpoint of the state after `step` steps.
  auto checkpoint = [&](long step, const Eigen::VectorXd& s, TimeStepper::State st, ModelHistory history,
                        std::string rows, double max_change) {
    return RunCheckpoint{.solver = setup.solver, .config_toml = setup.config_toml, .step = step, .dt = report.dt,
                         .state = s, .stepper = std::move(st), .history = std::move(history),
                         .initial = report.initial, .max_volume_change = max_change, .timeseries = std::move(rows),
                         .wall_seconds = wall()};
  };
  auto write_final_checkpoint = [&](long step, ModelHistory history) {
    report.checkpoint = out_dir / "checkpoint.bin";
    write_checkpoint(report.checkpoint, checkpoint(step, state, stepper.state(), std::move(history),
                                                   series->contents(), report.max_volume_change));
  };
  // The model's history after the last whole step, where an interruption abandoned a step that had
  // already changed it.
  std::optional<ModelHistory> history_of_last_step;

  ThreadGovernor governor = ThreadGovernor::for_this_run();  // from here on, every parallel loop uses its choice
  if (!setup.resume) record(0);
  report.last_step = report.first_step;
  ShapeDiagnostics now = report.initial;
  ProgressDisplay progress(!setup.quiet, report.first_step);
  for (long step = report.first_step + 1; step <= steps; ++step) {
    // The state before the step: the last good state should this step fail.
    const Eigen::VectorXd good_state = state;
    const TimeStepper::State good_stepper = stepper.state();
    const ModelHistory good_history = model.save_history();
    const std::size_t good_rows = series->contents().size();
    const double good_max_change = report.max_volume_change;

    std::string evaluation_trouble;  // the first failed evaluation of the step
    const double t = (step - 1) * report.dt;
    try {
      stepper.advance(state, t, report.dt, [&](double, const Eigen::VectorXd& y) {
        stop_if_interrupted();
        governor.begin_evaluation();
        Eigen::VectorXd u = model.velocity(y);
        if (evaluation_trouble.empty()) evaluation_trouble = model.evaluation_trouble();
        return u;
      });
    } catch (const Interrupted&) {  // inside the step: back to the state before it
      report.status = RunStatus::interrupted;
      report.signal = interrupt_signal();
      state = good_state;
      stepper.restore(good_stepper);
      history_of_last_step = good_history;
      break;
    }
    std::string trouble = step_trouble(model, stepper, evaluation_trouble, state);
    if (trouble.empty()) {
      now = model.diagnostics(state);
      report.max_volume_change = std::max(report.max_volume_change, std::abs(now.volume / report.initial.volume - 1.0));
      trouble = volume_trouble(now.volume, report.initial.volume, time.volume_change_limit);
    }
    if (!trouble.empty()) {
      report.status = RunStatus::failed;
      report.checkpoint = out_dir / "last_good_checkpoint.bin";
      const std::filesystem::path shape_dir = out_dir / "last_good";
      write_checkpoint(report.checkpoint, checkpoint(step - 1, good_state, good_stepper, good_history,
                                                     series->contents().substr(0, good_rows), good_max_change));
      std::filesystem::create_directories(shape_dir);
      const InterruptsDeferred deferred;
      model.write_snapshot(shape_dir, (step - 1) * report.dt, good_state);
      report.trouble = trouble_message(step, step * report.dt, trouble, step - 1, report.dt, report.checkpoint, shape_dir);
      state = good_state;
      break;
    }
    report.last_step = step;
    record(step);
    if (checkpoint_every > 0 && step % checkpoint_every == 0 && step < steps) write_final_checkpoint(step, model.save_history());
    progress.update(step * report.dt, time.t_end, step, steps, report.dt, stepper.last_stages(), now.D);
    if ((report.signal = interrupt_signal()) != 0 && step < steps) {
      report.status = RunStatus::interrupted;
      break;
    }
  }
  if (report.status != RunStatus::failed) {
    write_final_checkpoint(report.last_step, history_of_last_step ? *history_of_last_step : model.save_history());
  }
  report.evaluations = stepper.evaluations();
  report.final = model.diagnostics(state);
  report.final_state = std::move(state);
  report.wall_seconds = wall();
  report.threads = governor.max_threads();
  report.evaluations_with_one_thread = governor.evaluations_with_one();
  report.evaluations_with_all_threads = governor.evaluations_with_all();
  return report;
}

}  // namespace bendcap
