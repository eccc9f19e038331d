#pragma once
// The time loop shared by both solvers: fixed steps of an explicit integrator from t = 0 to
// t_end, a timeseries row every output.every, shape snapshots at output.snapshots, a check of
// the state after every step, and a progress line on a terminal.
//
// A Model provides
//   Eigen::VectorXd initial_state() const;
//   Eigen::VectorXd velocity(const Eigen::VectorXd& state) const;     // d state / dt
//   std::vector<std::string> timeseries_columns() const;               // starts with t,volume,area,a,b,D
//   std::vector<double> timeseries_row(double t, const Eigen::VectorXd& state) const;
//   ShapeDiagnostics diagnostics(const Eigen::VectorXd& state) const;
//   void write_snapshot(const std::filesystem::path& dir, double t, const Eigen::VectorXd& state) const;

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/diagnostics.hpp"
#include "common/output.hpp"
#include "common/parameters.hpp"
#include "common/time_integrators.hpp"

namespace bendcap {

/// A run that produced a non-finite state; what() names the step and the time.
class NumericalTrouble : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TimeLoopReport {
  long steps = 0;
  long evaluations = 0;        ///< velocity evaluations
  double dt = 0.0;             ///< the step used: t_end / steps, at most time.dt
  double wall_seconds = 0.0;
  ShapeDiagnostics initial, final;
  double max_volume_change = 0.0;  ///< max |V(t)/V(0) - 1| over the output times
  Eigen::VectorXd final_state;
};

/// A volume change beyond this fraction at an output time stops the run as numerically unstable
/// (the paper's runs kept volume to 1e-4; a runaway instability passes 5 % within a few steps).
inline constexpr double kVolumeChangeLimit = 0.05;

/// Steps needed to reach t_end with steps no longer than dt (at least one).
inline long step_count(double t_end, double dt) { return std::max(1L, static_cast<long>(std::ceil(t_end / dt - 1e-9))); }

template <class Model>
TimeLoopReport run_time_loop(const Model& model, const TimeParams& time, const OutputParams& output,
                             const std::filesystem::path& out_dir, bool quiet) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  TimeLoopReport report;
  report.steps = step_count(time.t_end, time.dt);
  report.dt = time.t_end > 0.0 ? time.t_end / double(report.steps) : time.dt;
  const long steps = time.t_end > 0.0 ? report.steps : 0;
  const long every = std::max(1L, std::lround(output.every / report.dt));
  auto is_snapshot_step = [&](long step) {
    for (double ts : output.snapshots)
      if (ts <= time.t_end + 1e-12 && std::lround(ts / report.dt) == step) return true;
    return false;
  };

  CsvWriter series(out_dir / "timeseries.csv", model.timeseries_columns());
  const std::filesystem::path snapshot_dir = out_dir / "snapshots";
  std::filesystem::create_directories(snapshot_dir);
  const bool progress = !quiet && isatty(fileno(stderr));

  Eigen::VectorXd state = model.initial_state();
  report.initial = model.diagnostics(state);
  auto record = [&](long step) {
    const double t = step * report.dt;
    if (step % every == 0 || step == steps) {
      const std::vector<double> row = model.timeseries_row(t, state);
      series.row(row);
      const double change = std::abs(row[1] / report.initial.volume - 1.0);  // row = t, volume, ...
      report.max_volume_change = std::max(report.max_volume_change, change);
      if (!(change <= kVolumeChangeLimit))
        throw NumericalTrouble("volume changed by " + std::to_string(100.0 * change) + " % at t = " + std::to_string(t) +
                               " (step " + std::to_string(step) + "): the run is unstable; the rows up to this one are in " +
                               (out_dir / "timeseries.csv").string() + " — try a smaller time.dt or the rkc integrator");
    }
    if (is_snapshot_step(step)) model.write_snapshot(snapshot_dir, t, state);
  };
  record(0);
  TimeStepper stepper(time.integrator);
  auto last_progress = start;
  for (long step = 1; step <= steps; ++step) {
    const double t = (step - 1) * report.dt;
    stepper.advance(state, t, report.dt, [&](double, const Eigen::VectorXd& y) { return model.velocity(y); });
    if (!state.allFinite())
      throw NumericalTrouble("non-finite marker positions after step " + std::to_string(step) + " (t = " +
                             std::to_string(step * report.dt) + "); the rows up to the last good output time are in " +
                             (out_dir / "timeseries.csv").string() + " — try a smaller time.dt or the rkc integrator");
    record(step);
    if (progress && clock::now() - last_progress > std::chrono::seconds(1)) {
      last_progress = clock::now();
      const double elapsed = std::chrono::duration<double>(last_progress - start).count();
      std::fprintf(stderr, "\r  t = %.4f / %.4f  step %ld / %ld  ETA %.0f s   ", step * report.dt, time.t_end, step,
                   steps, elapsed * double(steps - step) / double(step));
    }
  }
  if (progress) std::fprintf(stderr, "\r%80s\r", "");
  report.evaluations = stepper.evaluations();
  report.final = model.diagnostics(state);
  report.final_state = std::move(state);
  report.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  return report;
}

}  // namespace bendcap
