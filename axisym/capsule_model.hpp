#pragma once
// The axisymmetric capsule: markers on the meridian, their reference state, the membrane laws,
// and the velocity of the markers from the boundary-integral equation (2.2) of [Pozrikidis2001].
// The state vector is [x_0..x_N, sigma_0..sigma_N] (markers from the pole of smallest x).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "axisym/boundary_integral.hpp"
#include "axisym/membrane_mechanics.hpp"
#include "axisym/meridian_basis.hpp"
#include "common/checkpoint.hpp"
#include "common/diagnostics.hpp"
#include "common/gmres.hpp"
#include "common/model.hpp"
#include "axisym/parameters.hpp"
#include "common/shape_modes.hpp"

namespace bendcap::axisym {

/// Everything computed from one state: what the snapshots show, and the marker velocity.
struct CapsuleEvaluation {
  MeridianGeometry geometry;
  MembraneLoads loads;
  Eigen::VectorXd velocity;  ///< [u_x; u_sigma] at the markers
};

class CapsuleModel {
 public:
  explicit CapsuleModel(const Params& params);

  int markers() const { return basis_.nodes(); }
  const Eigen::VectorXd& initial_state() const { return initial_state_; }

  CapsuleEvaluation evaluate(const Eigen::VectorXd& state) const;
  Eigen::VectorXd velocity(const Eigen::VectorXd& state) const { return evaluate(state).velocity; }

  /// Volume and area by Gauss quadrature of the spectral meridian; a, b from its extrema.
  ShapeDiagnostics diagnostics(const Eigen::VectorXd& state) const;

  /// The surface of revolution as a quadrature: the Gauss points of the meridian, swept about x.
  SurfaceQuadrature surface_quadrature(const Eigen::VectorXd& state) const;

  /// timeseries.csv: the shared columns of common/timeseries_columns.hpp, then dimple: a minus
  /// half the thickness along the axis (> 0 while the shape is dimpled at the axis, as a biconcave
  /// disk; 0 once its thickness is largest on the axis).
  std::vector<std::string> timeseries_columns() const;
  std::vector<double> timeseries_row(double t, const Eigen::VectorXd& state) const;
  /// snapshots/meridian_t<T>.csv: the markers with every membrane field (see the README).
  void write_snapshot(const std::filesystem::path& dir, double t, const Eigen::VectorXd& state) const;

 private:
  Params params_;
  MeridianBasis basis_;
  NodeOperators operators_;
  BoundaryIntegral integral_;
  PointSet diagnostics_points_;
  MembraneLaw membrane_;
  BendingLaw bending_;
  MembraneReference reference_;
  Eigen::VectorXd initial_state_;
  mutable SolveReport last_solve_{0, 0.0, true};  // of the last evaluation (lambda = 1: none)

 public:
  // For the time loop's checkpoints and checks (common/time_loop.hpp).

  /// The model keeps no history between evaluations (evaluate() is a pure function of the
  /// state): the history is empty.
  ModelHistory save_history() const { return {}; }
  /// Accepts only the empty history of save_history(); CheckpointError otherwise.
  void restore_history(const ModelHistory& history);
  /// "" or what is wrong with the meridian: an interior marker on or across the axis
  /// (sigma <= 0), two neighbouring markers collapsed to below kMinSpacingRatio of their initial
  /// spacing, or two non-neighbouring marker intervals crossing.
  std::string state_trouble(const Eigen::VectorXd& state) const;
  /// "" or, at lambda != 1, that GMRES did not solve eq. (2.2) of the last evaluation.
  std::string evaluation_trouble() const;
  /// GMRES's relative residual for eq. (2.2) at lambda != 1: 7-8 iterations from u = rhs (64-256
  /// elements, the figure-2 spheroid), the velocity within 1e-13 of an LU solve of the same
  /// system, as close as the LU's own rounding.
  static constexpr double kSolveTolerance = 1e-12;
  /// Neighbouring markers this much closer than at t = 0 no longer resolve the meridian.
  static constexpr double kMinSpacingRatio = 1e-4;
};

static_assert(Model<CapsuleModel>);  // the contract of the time loop, common/model.hpp

}  // namespace bendcap::axisym
