#pragma once
// The time loop shared by both solvers: fixed steps of an explicit integrator from t = 0 (or from
// a checkpoint) to t_end, a timeseries row every output.every, shape snapshots at
// output.snapshots, checks of the state after every step, checkpoints (every
// output.checkpoint_every, and every TimeLoopSetup::checkpoint_wall_seconds of wall time),
// interruption by SIGINT/SIGTERM, a progress line, and the thread count chosen by measurement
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
  long substeps = 0;           ///< time.tolerance > 0: sub-steps accepted since t = 0
  long rejected_substeps = 0;  ///< time.tolerance > 0: sub-steps rejected since t = 0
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
  double progress_every = 30.0;               ///< ProgressDisplay: the period of its lines off a terminal [s]
  /// Wall time [s] after which a checkpoint is written at the next whole step, whatever
  /// output.checkpoint_every says: a run killed without warning (SIGKILL, a lost node) loses at
  /// most this much. Ten minutes: at level 5 a checkpoint takes well under a second to write.
  double checkpoint_wall_seconds = 600.0;
  /// The key that refines the solver's mesh, named in the cure of a failed step.
  std::string resolution_key = "the discretization";
};

/// The message of a failed step: the step, the time, the check, the last good state, the cure.
std::string trouble_message(long step, double t, const std::string& check, long good_step, double dt, double tolerance,
                            const std::filesystem::path& good_checkpoint, const std::filesystem::path& good_shape,
                            const std::string& resolution_key);

/// The progress line: time, step, step size and rkc stages, D, and the estimated time left.
std::string progress_line(double t, double t_end, long step, long steps, double dt, int stages, double D,
                          double eta_seconds);

/// The progress line on stderr: on a terminal rewritten in place at most once a second and cleared
/// at the end; otherwise (a batch job's log) a line of its own every `every` seconds (0: none).
class ProgressDisplay {
 public:
  /// Shown only when `shown` (not --quiet); `first_step` is where this invocation starts, for the
  /// estimate of the time left.
  ProgressDisplay(bool shown, long first_step, double every);
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;
  void update(double t, double t_end, long step, long steps, double dt, int stages, double D);

 private:
  bool terminal_;
  std::chrono::duration<double> every_;  // between lines; zero: no line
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

/// The outputs of whole steps: a timeseries row every output.every and at the end, the shape
/// snapshots at output.snapshots.
template <Model M>
class StepOutputs {
 public:
  /// A new timeseries.csv, or (resume) the one of the checkpoint continued.
  StepOutputs(const M& model, const RunParams& params, long steps, double dt, const std::filesystem::path& out_dir,
              const RunCheckpoint* resume)
      : model_(model), output_(params.output), t_end_(params.time.t_end), steps_(steps), dt_(dt),
        every_(steps_between(params.output.every, dt)), snapshot_dir_(out_dir / "snapshots") {
    std::filesystem::create_directories(snapshot_dir_);
    const std::filesystem::path path = out_dir / "timeseries.csv";
    if (resume)
      series_.emplace(path, model.timeseries_columns(), resume->timeseries);
    else
      series_.emplace(path, model.timeseries_columns());
  }
  /// The outputs of the state after `step` steps, written whole.
  void record(long step, const Eigen::VectorXd& state) {
    const InterruptsDeferred deferred;
    const double t = step * dt_;
    if (step % every_ == 0 || step == steps_) series_->row(model_.timeseries_row(t, state));
    if (is_snapshot_step(step)) model_.write_snapshot(snapshot_dir_, t, state);
  }
  /// The timeseries written so far, header included, as a checkpoint carries it.
  const std::string& rows() const { return series_->contents(); }

 private:
  bool is_snapshot_step(long step) const {
    for (double ts : output_.snapshots)  // 1e-12: a snapshot time written as t_end counts as t_end
      if (ts <= t_end_ + 1e-12 && snapshot_step(ts, dt_) == step) return true;
    return false;
  }
  const M& model_;
  const OutputParams& output_;
  double t_end_;
  long steps_;
  double dt_;
  long every_;
  std::filesystem::path snapshot_dir_;
  std::optional<CsvWriter> series_;
};

/// Everything a step changes, as it was before the step: where a failed or interrupted step goes
/// back to.
struct StepStart {
  Eigen::VectorXd state;
  TimeStepper::State stepper;
  ModelHistory history;
  std::size_t rows;  ///< the length of the timeseries text
  double max_volume_change;
};

/// One step of the integrator from t, every velocity evaluation behind an interruption point and
/// counted by the governor. Returns the first failed evaluation's trouble, or ""; throws
/// Interrupted.
template <Model M>
std::string take_step(const M& model, TimeStepper& stepper, ThreadGovernor& governor, Eigen::VectorXd& state,
                      double t, double dt) {
  std::string evaluation_trouble;
  auto velocity = [&](double, const Eigen::VectorXd& y) {
    stop_if_interrupted();
    governor.begin_evaluation();
    Eigen::VectorXd u = model.velocity(y);
    if (evaluation_trouble.empty()) evaluation_trouble = model.evaluation_trouble();
    return u;
  };
  // The implicit step's preconditioner, where the model has one (the 3D spectral mechanics).
  auto preconditioner = [&](const Eigen::VectorXd& y, double gamma_dt) -> LinearOperator {
    if constexpr (StagePreconditioned<M>)
      return model.stage_preconditioner(y, gamma_dt);
    else
      return {};
  };
  stepper.advance(state, t, dt, velocity, preconditioner);
  return evaluation_trouble;
}

/// After a failed step: the last good state (the checkpoint `good`) as DIR/last_good_checkpoint.bin
/// and its shape in DIR/last_good/; the report says what failed, where, and the cure.
template <Model M>
void keep_last_good(const M& model, const RunCheckpoint& good, const TimeLoopSetup& setup, double tolerance,
                    const std::string& trouble, TimeLoopReport& report) {
  const std::filesystem::path& out_dir = setup.out_dir;
  report.status = RunStatus::failed;
  report.checkpoint = out_dir / "last_good_checkpoint.bin";
  const std::filesystem::path shape_dir = out_dir / "last_good";
  write_checkpoint(report.checkpoint, good);
  std::filesystem::create_directories(shape_dir);
  const InterruptsDeferred deferred;
  model.write_snapshot(shape_dir, good.step * report.dt, good.state);
  const long step = good.step + 1;
  report.trouble = trouble_message(step, step * report.dt, trouble, good.step, report.dt, tolerance, report.checkpoint,
                                   shape_dir, setup.resolution_key);
}

template <Model M>
TimeLoopReport run_time_loop(const M& model, const RunParams& params, const TimeLoopSetup& setup) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const TimeParams& time = params.time;
  const std::filesystem::path& out_dir = setup.out_dir;
  TimeLoopReport report;
  report.steps = step_count(time.t_end, time.dt);
  report.dt = step_length(time);
  const long steps = time.t_end > 0.0 ? report.steps : 0;
  const long checkpoint_every =
      params.output.checkpoint_every > 0.0 ? steps_between(params.output.checkpoint_every, report.dt) : 0;

  StepOutputs<M> outputs(model, params, steps, report.dt, out_dir, setup.resume);
  TimeStepper stepper(time.integrator, time.tolerance);
  Eigen::VectorXd state;
  double wall_before = 0.0;  // wall time of earlier invocations
  if (setup.resume) {
    state = setup.resume->state;
    stepper.restore(setup.resume->stepper);
    report.initial = setup.resume->initial;
    report.max_volume_change = setup.resume->max_volume_change;
    report.first_step = setup.resume->step;
    wall_before = setup.resume->wall_seconds;
  } else {
    state = model.initial_state();
    report.initial = model.diagnostics(state);
  }
  auto wall = [&] { return wall_before + std::chrono::duration<double>(clock::now() - start).count(); };
  // A checkpoint of the state after `step` steps.
  auto checkpoint = [&](long step, const StepStart& s) {
    return RunCheckpoint{.solver = setup.solver, .config_toml = setup.config_toml, .step = step, .dt = report.dt,
                         .state = s.state, .stepper = s.stepper, .history = s.history,
                         .initial = report.initial, .max_volume_change = s.max_volume_change,
                         .timeseries = outputs.rows().substr(0, s.rows), .wall_seconds = wall()};
  };
  auto now_as_start = [&](ModelHistory history) {
    return StepStart{state, stepper.state(), std::move(history), outputs.rows().size(), report.max_volume_change};
  };
  auto write_final_checkpoint = [&](long step, ModelHistory history) {
    report.checkpoint = out_dir / "checkpoint.bin";
    write_checkpoint(report.checkpoint, checkpoint(step, now_as_start(std::move(history))));
  };
  // The model's history after the last whole step, where an interruption abandoned a step that had
  // already changed it.
  std::optional<ModelHistory> history_of_last_step;

  ThreadGovernor governor = ThreadGovernor::for_this_run();  // from here on, every parallel loop uses its choice
  if (!setup.resume) outputs.record(0, state);
  report.last_step = report.first_step;
  ShapeDiagnostics now = report.initial;
  ProgressDisplay progress(!setup.quiet, report.first_step, setup.progress_every);
  auto last_checkpoint = clock::now();
  for (long step = report.first_step + 1; step <= steps; ++step) {
    const StepStart good = now_as_start(model.save_history());  // the last good state should this step fail
    std::string trouble;
    try {
      trouble = take_step(model, stepper, governor, state, (step - 1) * report.dt, report.dt);
    } catch (const Interrupted&) {  // inside the step: back to the state before it
      report.status = RunStatus::interrupted;
      report.signal = interrupt_signal();
      state = good.state;
      stepper.restore(good.stepper);
      history_of_last_step = good.history;
      break;
    }
    trouble = step_trouble(model, stepper, trouble, state);
    if (trouble.empty()) {
      now = model.diagnostics(state);
      report.max_volume_change = std::max(report.max_volume_change, std::abs(now.volume / report.initial.volume - 1.0));
      trouble = volume_trouble(now.volume, report.initial.volume, time.volume_change_limit);
    }
    if (!trouble.empty()) {
      keep_last_good(model, checkpoint(step - 1, good), setup, time.tolerance, trouble, report);
      state = good.state;
      break;
    }
    report.last_step = step;
    outputs.record(step, state);
    const bool wall_due = std::chrono::duration<double>(clock::now() - last_checkpoint).count() >= setup.checkpoint_wall_seconds;
    if (((checkpoint_every > 0 && step % checkpoint_every == 0) || wall_due) && step < steps) {
      write_final_checkpoint(step, model.save_history());
      last_checkpoint = clock::now();
    }
    const double step_shown = time.tolerance > 0.0 ? std::min(stepper.substep(), report.dt) : report.dt;
    progress.update(step * report.dt, time.t_end, step, steps, step_shown, stepper.last_stages(), now.D);
    if ((report.signal = interrupt_signal()) != 0 && step < steps) {
      report.status = RunStatus::interrupted;
      break;
    }
  }
  if (report.status != RunStatus::failed) {
    write_final_checkpoint(report.last_step, history_of_last_step ? *history_of_last_step : model.save_history());
  }
  report.evaluations = stepper.evaluations();
  report.substeps = stepper.substeps();
  report.rejected_substeps = stepper.rejections();
  report.final = model.diagnostics(state);
  report.final_state = std::move(state);
  report.wall_seconds = wall();
  report.threads = governor.max_threads();
  report.evaluations_with_one_thread = governor.evaluations_with_one();
  report.evaluations_with_all_threads = governor.evaluations_with_all();
  return report;
}

}  // namespace bendcap
