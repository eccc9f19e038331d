#pragma once
// What a capsule model gives the shared time loop (common/time_loop.hpp) and the solver binaries
// (common/solver_main.hpp), as a C++20 concept: both solvers' CapsuleModel satisfy it.

#include <Eigen/Core>
#include <concepts>
#include <filesystem>
#include <string>
#include <vector>

#include "common/checkpoint.hpp"
#include "common/diagnostics.hpp"
#include "common/gmres.hpp"

namespace bendcap {

template <class M>
concept Model = requires(const M& model, M& restorable, const Eigen::VectorXd& state, double t,
                         const std::filesystem::path& dir, const ModelHistory& history) {
  { model.initial_state() } -> std::convertible_to<Eigen::VectorXd>;
  /// d state / dt; NaN entries when the evaluation failed (evaluation_trouble() says why).
  { model.velocity(state) } -> std::convertible_to<Eigen::VectorXd>;
  /// The header of timeseries.csv: shape_columns() (common/timeseries_columns.hpp), then the model's own.
  { model.timeseries_columns() } -> std::same_as<std::vector<std::string>>;
  /// One row of timeseries.csv; rows are requested in time order.
  { model.timeseries_row(t, state) } -> std::same_as<std::vector<double>>;
  { model.diagnostics(state) } -> std::same_as<ShapeDiagnostics>;
  /// The shape snapshot files of time t into dir.
  model.write_snapshot(dir, t, state);
  /// The mutable history a checkpoint must carry for a restart to continue bit for bit.
  { model.save_history() } -> std::same_as<ModelHistory>;
  restorable.restore_history(history);
  /// "" or a diagnosis of degenerate geometry.
  { model.state_trouble(state) } -> std::same_as<std::string>;
  /// "" or why the last velocity evaluation failed or was refused.
  { model.evaluation_trouble() } -> std::same_as<std::string>;
};

/// A model that gives the implicit step (time.integrator = ros2, common/time_integrators.hpp) a
/// preconditioner of its stage matrix I - gamma_dt J at a state, valid until the next call; the time
/// loop uses it where a model has one (an empty operator: none).
template <class M>
concept StagePreconditioned = requires(const M& model, const Eigen::VectorXd& state, double gamma_dt) {
  { model.stage_preconditioner(state, gamma_dt) } -> std::convertible_to<LinearOperator>;
};

}  // namespace bendcap
