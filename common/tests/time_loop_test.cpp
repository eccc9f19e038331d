// Tests of common/time_loop on a toy model: restart bit for bit (with an integrator state and a
// model history that both matter), interruption inside a step, and the last good state of a
// failed check.

#include "common/time_loop.hpp"

#include <gtest/gtest.h>

#include <csignal>

#include "common/config.hpp"
#include "common/tests/scratch_files.hpp"

namespace bendcap {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() { return testing_support::scratch_dir("time_loop_test"); }
using testing_support::read_all;

/// dy/dt = -diag(1, 30, 900) y + 1e-3 m, a stiff decay whose velocity also depends on a
/// remembered value m (the last velocity's first entry), as the 3D model's GMRES warm start
/// makes its velocity depend on its history. Optional hooks: a signal after `interrupt_after`
/// evaluations, a failed geometry check once y(0) < `trouble_below`.
class ToyModel {
 public:
  Eigen::VectorXd initial_state() const { return Eigen::Vector3d(1.0, -0.5, 0.25); }
  Eigen::VectorXd velocity(const Eigen::VectorXd& y) const {
    if (++evaluations_ == interrupt_after) request_interrupt(SIGTERM);
    Eigen::VectorXd u = -(Eigen::Vector3d(1.0, 30.0, 900.0).array() * y.array()).matrix();
    u.array() += 1e-3 * memory_;
    memory_ = u(0);
    return u;
  }
  std::vector<std::string> timeseries_columns() const { return {"t", "volume", "area", "a", "b", "D"}; }
  std::vector<double> timeseries_row(double t, const Eigen::VectorXd& y) const {
    const ShapeDiagnostics d = diagnostics(y);
    return {t, d.volume, d.area, d.a, d.b, d.D};
  }
  ShapeDiagnostics diagnostics(const Eigen::VectorXd& y) const { return {1.0, 2.0, y(0), y(1), y(2)}; }
  void write_snapshot(const fs::path& dir, double t, const Eigen::VectorXd& y) const {
    if (interrupt_in_snapshot) {  // as a 3D snapshot's velocity evaluation meets a safe point
      request_interrupt(SIGTERM);
      stop_if_interrupted();
    }
    write_csv(dir / ("toy_t" + std::to_string(t) + ".csv"), {"y0", "y1", "y2"}, {{y(0), y(1), y(2)}});
  }
  ModelHistory save_history() const { return {{"memory", {memory_}}}; }
  void restore_history(const ModelHistory& h) { memory_ = h.at("memory").at(0); }
  std::string state_trouble(const Eigen::VectorXd& y) const { return y(0) < trouble_below ? "toy trouble" : ""; }
  std::string evaluation_trouble() const {
    return fail_solve_at >= 0 && evaluations_ == fail_solve_at ? "linear solve failed: toy" : "";
  }

  long interrupt_after = -1;
  bool interrupt_in_snapshot = false;
  long fail_solve_at = -1;  ///< the evaluation whose solve fails
  double trouble_below = -1.0;

 private:
  mutable double memory_ = 0.0;
  mutable long evaluations_ = 0;
};

/// The configuration text a checkpoint of the toy runs carries (the time loop stores, never reads it).
constexpr const char* kToyConfig = "[bending]\nmodulus = 1.0\n";

RunParams toy_params(IntegratorKind integrator, long steps, double tolerance = 0.0) {
  RunParams p;
  p.bending.modulus = 1.0;
  p.time.integrator = integrator;
  p.time.tolerance = tolerance;
  p.time.dt = 1.0 / 64.0;  // exact in binary: any t_end = k dt keeps the step
  p.time.t_end = double(steps) / 64.0;
  p.output.every = p.time.dt;
  p.output.snapshots = {};
  return p;
}

TimeLoopReport run(const ToyModel& model, const RunParams& p, const fs::path& dir, const RunCheckpoint* resume = nullptr) {
  install_interrupt_handlers();  // clears an earlier request
  fs::create_directories(dir);
  return run_time_loop(model, p, TimeLoopSetup{dir, true, SolverKind::axisym, kToyConfig, resume});
}

/// An integrator, and its time.tolerance (ros2's sub-steps).
struct Integration {
  IntegratorKind integrator;
  double tolerance = 0.0;
};

class TimeLoopRestart : public ::testing::TestWithParam<Integration> {};

TEST_P(TimeLoopRestart, TwoNStepsEqualNStepsRestartNSteps) {
  const fs::path dir = scratch_dir();
  const long n = 30;  // past the rkc spectral-radius refresh (25 steps), so that it matters
  auto params = [](long steps) { return toy_params(GetParam().integrator, steps, GetParam().tolerance); };
  const TimeLoopReport straight = run(ToyModel(), params(2 * n), dir / "straight");
  run(ToyModel(), params(n), dir / "split");
  const RunCheckpoint c = read_checkpoint(dir / "split" / "checkpoint.bin");
  EXPECT_EQ(c.step, n);
  ToyModel resumed;
  resumed.restore_history(c.history);
  const TimeLoopReport split = run(resumed, params(2 * n), dir / "split", &c);
  EXPECT_EQ(split.status, RunStatus::complete);
  EXPECT_EQ(split.first_step, n);
  EXPECT_EQ(split.final_state, straight.final_state);  // ==: bit for bit
  EXPECT_EQ(split.evaluations, straight.evaluations);
  EXPECT_EQ(split.substeps, straight.substeps);
  EXPECT_EQ(split.rejected_substeps, straight.rejected_substeps);
  if (GetParam().tolerance > 0.0) {
    EXPECT_GT(straight.substeps, 2 * n) << "the stiff start takes sub-steps";
  }
  EXPECT_EQ(read_all(dir / "split" / "timeseries.csv"), read_all(dir / "straight" / "timeseries.csv"));

  // Without the model's history the continuation differs: the test can tell.
  const TimeLoopReport forgetful = run(ToyModel(), params(2 * n), dir / "forgetful", &c);
  EXPECT_NE(forgetful.final_state, straight.final_state);
}

INSTANTIATE_TEST_SUITE_P(Integrators, TimeLoopRestart,
                         ::testing::Values(Integration{IntegratorKind::euler}, Integration{IntegratorKind::rk4},
                                           Integration{IntegratorKind::rkc}, Integration{IntegratorKind::ros2},
                                           Integration{IntegratorKind::ros2, 1e-4}),
                         [](const auto& test) {
                           return std::string(name_of(test.param.integrator)) +
                                  (test.param.tolerance > 0.0 ? "_substeps" : "");
                         });

// The signal arrives inside step 3 (rk4: evaluations 9-12); the loop notices it before the next
// evaluation, abandons step 3, and keeps step 2 with the model history of step 2, so a restart
// continues as if never stopped.
TEST(TimeLoopInterrupt, AbandonsTheStepInProgressAndCheckpointsTheLastWholeStep) {
  const fs::path dir = scratch_dir();
  const RunParams p = toy_params(IntegratorKind::rk4, 6);
  ToyModel model;
  model.interrupt_after = 10;
  const TimeLoopReport r = run(model, p, dir / "interrupted");
  EXPECT_EQ(r.status, RunStatus::interrupted);
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_EQ(r.last_step, 2);
  EXPECT_EQ(r.checkpoint, dir / "interrupted" / "checkpoint.bin");
  const RunCheckpoint c = read_checkpoint(r.checkpoint);
  EXPECT_EQ(c.step, 2);
  EXPECT_EQ(c.stepper.evaluations, 8);
  const std::string rows = read_all(dir / "interrupted" / "timeseries.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 1 + 3) << "header and the rows of steps 0..2";

  const TimeLoopReport straight = run(ToyModel(), p, dir / "straight");
  ToyModel resumed;
  resumed.restore_history(c.history);
  const TimeLoopReport continued = run(resumed, p, dir / "interrupted", &c);
  EXPECT_EQ(continued.status, RunStatus::complete) << continued.trouble;
  EXPECT_EQ(continued.final_state, straight.final_state);  // ==: bit for bit
  EXPECT_EQ(read_all(dir / "interrupted" / "timeseries.csv"), read_all(dir / "straight" / "timeseries.csv"));
}

// A signal while a step's outputs are written (a snapshot) lets them finish: the snapshot is on
// disk, and the run stops at the next safe point, the first evaluation of the next step.
TEST(TimeLoopInterrupt, TheOutputsOfAWholeStepAreWrittenWhole) {
  const fs::path dir = scratch_dir();
  RunParams p = toy_params(IntegratorKind::rk4, 6);
  p.output.snapshots = {2.0 / 64.0};
  ToyModel model;
  model.interrupt_in_snapshot = true;
  const TimeLoopReport r = run(model, p, dir);
  EXPECT_EQ(r.status, RunStatus::interrupted);
  EXPECT_EQ(r.last_step, 2);
  EXPECT_EQ(read_checkpoint(r.checkpoint).step, 2);
  EXPECT_TRUE(fs::exists(dir / "snapshots" / ("toy_t" + std::to_string(2.0 / 64.0) + ".csv")));
}

TEST(TimeLoopTrouble, AFailedCheckKeepsTheLastGoodStateAndSaysWhere) {
  const fs::path dir = scratch_dir();
  ToyModel model;
  model.trouble_below = 0.9;  // y0 = exp(-t) passes 0.9 at t = 0.105: during step 7 (dt = 1/64)
  const TimeLoopReport r = run(model, toy_params(IntegratorKind::rk4, 100), dir);
  EXPECT_EQ(r.status, RunStatus::failed);
  EXPECT_EQ(r.last_step, 6);
  EXPECT_NE(r.trouble.find("step 7 (t = 0.109375) failed the check: toy trouble"), std::string::npos) << r.trouble;
  EXPECT_NE(r.trouble.find((dir / "last_good_checkpoint.bin").string()), std::string::npos) << r.trouble;
  EXPECT_NE(r.trouble.find("likely cure"), std::string::npos) << r.trouble;
  const RunCheckpoint good = read_checkpoint(dir / "last_good_checkpoint.bin");
  EXPECT_EQ(good.step, 6);
  EXPECT_EQ(good.state, r.final_state);
  EXPECT_GE(good.state(0), 0.9);
  EXPECT_EQ(std::count(good.timeseries.begin(), good.timeseries.end(), '\n'), 1 + 7) << "rows of steps 0..6";
  EXPECT_FALSE(fs::is_empty(dir / "last_good"));
}

// With ros2's sub-steps the cure names their tolerance, which is what sets the step then.
TEST(TimeLoopTrouble, AFailedCheckOfSubstepsNamesTheTolerance) {
  const fs::path dir = scratch_dir();
  ToyModel model;
  model.trouble_below = 0.9;
  const TimeLoopReport r = run(model, toy_params(IntegratorKind::ros2, 100, 1e-4), dir);
  EXPECT_EQ(r.status, RunStatus::failed);
  EXPECT_NE(r.trouble.find("likely cure: a smaller time.tolerance (now 0.0001), or a finer mesh"), std::string::npos)
      << r.trouble;
}

TEST(TimeLoopTrouble, AFailedSolveInAnyStageFailsTheStep) {
  const fs::path dir = scratch_dir();
  ToyModel model;
  model.fail_solve_at = 6;  // the second stage of step 2 of rk4: the step's last stage solves fine
  const TimeLoopReport r = run(model, toy_params(IntegratorKind::rk4, 100), dir);
  EXPECT_EQ(r.status, RunStatus::failed);
  EXPECT_EQ(r.last_step, 1);
  EXPECT_NE(r.trouble.find("step 2 (t = 0.03125) failed the check: linear solve failed: toy"), std::string::npos)
      << r.trouble;
  EXPECT_EQ(read_checkpoint(dir / "last_good_checkpoint.bin").step, 1);
}

TEST(TimeLoopTrouble, VolumeBeyondTheConfiguredLimitFails) {
  const fs::path dir = scratch_dir();
  RunParams p = toy_params(IntegratorKind::euler, 10);
  class Shrinking : public ToyModel {
   public:
    ShapeDiagnostics diagnostics(const Eigen::VectorXd& y) const { return {y(0), 2.0, y(0), y(1), y(2)}; }
  };
  p.time.volume_change_limit = 0.05;  // V = y0 = exp(-t) loses 5 % at t = 0.051: step 4
  const TimeLoopReport r = run_time_loop(Shrinking(), p, TimeLoopSetup{dir, true, SolverKind::axisym, kToyConfig});
  EXPECT_EQ(r.status, RunStatus::failed);
  EXPECT_NE(r.trouble.find("step 4 "), std::string::npos) << r.trouble;
  EXPECT_NE(r.trouble.find("runaway volume change"), std::string::npos) << r.trouble;
}

// A spectrum far too stiff for the step (rates 1e12): rkc would need ~1.7e5 stages. The step is
// refused as numerical trouble naming the radius, dt and the cure, not taken for minutes.
TEST(TimeLoopTrouble, AnRkcStepBeyondTheStageLimitFailsNamingTheRadiusAndTheCure) {
  const fs::path dir = scratch_dir();
  class Stiff : public ToyModel {
   public:
    Eigen::VectorXd velocity(const Eigen::VectorXd& y) const { return -1e12 * y; }
  };
  const TimeLoopReport r = run_time_loop(Stiff(), toy_params(IntegratorKind::rkc, 10),
                                         TimeLoopSetup{dir, true, SolverKind::axisym, ""});
  EXPECT_EQ(r.status, RunStatus::failed);
  EXPECT_EQ(r.last_step, 0);
  EXPECT_NE(r.trouble.find("step 1 (t = 0.015625) failed the check: rkc step refused: the spectral radius estimate 1.2e+12 "
                           "at dt = 0.01562"),
            std::string::npos)
      << r.trouble;
  EXPECT_NE(r.trouble.find("the cure: time.dt <= "), std::string::npos) << r.trouble;
  EXPECT_LT(r.evaluations, 100) << "the power method and one evaluation, no stages";
  EXPECT_EQ(read_checkpoint(dir / "last_good_checkpoint.bin").step, 0);
  fs::remove_all(dir);
}

// output.every and output.checkpoint_every far beyond the run (1e300 / dt overflows a long):
// the first and the last row, the final checkpoint only; not a row and a checkpoint every step.
TEST(TimeLoopOutput, IntervalsBeyondTheRunGiveTheFirstAndLastRowsOnly) {
  const fs::path dir = scratch_dir();
  RunParams p = toy_params(IntegratorKind::euler, 10);
  p.output.every = 1e300;
  p.output.checkpoint_every = 1e300;
  const TimeLoopReport r = run(ToyModel(), p, dir);
  EXPECT_EQ(r.status, RunStatus::complete);
  const std::string rows = read_all(dir / "timeseries.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 1 + 2) << rows;
  EXPECT_EQ(read_checkpoint(dir / "checkpoint.bin").step, 10);
  fs::remove_all(dir);
}

TEST(ProgressLine, ShowsTheStepSizeDAndTheTimeLeft) {
  const std::string line = progress_line(0.5, 1.0, 500, 1000, 1e-3, 7, 0.123456, 3725.0);
  EXPECT_NE(line.find("step 500 / 1000"), std::string::npos) << line;
  EXPECT_NE(line.find("dt = 0.001 (7 stages)"), std::string::npos) << line;
  EXPECT_NE(line.find("D = 0.12346"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 1 h 2 min"), std::string::npos) << line;
}

// TimeLoopSetup::checkpoint_wall_seconds: a checkpoint at the first whole step after that much
// wall time, whatever output.checkpoint_every says (0 here: otherwise only at the end). With 0 s
// every step writes one; the run and its outputs are the same as without.
TEST(TimeLoopCheckpoints, AWallClockIntervalWritesCheckpointsDuringTheRun) {
  const fs::path dir = scratch_dir();
  const RunParams p = toy_params(IntegratorKind::rk2, 20);
  /// Records, at each evaluation, the step of the checkpoint on disk (-1: none).
  class Watching : public ToyModel {
   public:
    explicit Watching(fs::path file) : file_(std::move(file)) {}
    Eigen::VectorXd velocity(const Eigen::VectorXd& y) const {
      seen.push_back(fs::exists(file_) ? read_checkpoint(file_).step : -1);
      return ToyModel::velocity(y);
    }
    mutable std::vector<long> seen;

   private:
    fs::path file_;
  };
  const auto run_with = [&](const fs::path& out, double wall_seconds) {
    install_interrupt_handlers();
    fs::create_directories(out);
    Watching model(out / "checkpoint.bin");
    TimeLoopSetup setup{out, true, SolverKind::axisym, kToyConfig, nullptr};
    setup.checkpoint_wall_seconds = wall_seconds;
    const TimeLoopReport report = run_time_loop(model, p, setup);
    return std::pair{report, model.seen};
  };
  const auto [often, seen_often] = run_with(dir / "often", 0.0);
  const auto [never, seen_never] = run_with(dir / "never", 1e9);
  // rk2: two evaluations a step; during step s (from 1) the checkpoint of step s - 1 is on disk.
  ASSERT_EQ(seen_often.size(), 40u);
  for (std::size_t e = 2; e < seen_often.size(); ++e) EXPECT_EQ(seen_often[e], long(e / 2)) << "evaluation " << e;
  EXPECT_EQ(*std::max_element(seen_never.begin(), seen_never.end()), -1);
  EXPECT_EQ(often.final_state, never.final_state);
  EXPECT_EQ(read_all(dir / "often" / "timeseries.csv"), read_all(dir / "never" / "timeseries.csv"));
  EXPECT_EQ(read_checkpoint(dir / "often" / "checkpoint.bin").step, 20);
}

}  // namespace
}  // namespace bendcap
