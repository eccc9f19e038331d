#pragma once
// The 3D capsule: nodes of the six-node mesh moving with the fluid, their reference state, the
// membrane laws, and the node velocity from the boundary-integral equation (2.2) of
// [Pozrikidis2001]. The state vector holds the node positions node-major [x0 y0 z0 x1 ...].

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/checkpoint.hpp"
#include "common/diagnostics.hpp"
#include "common/model.hpp"
#include "threed/parameters.hpp"
#include "threed/boundary_integral.hpp"
#include "common/gmres.hpp"
#include "threed/membrane_mechanics.hpp"
#include "threed/mesh.hpp"
#include "threed/mirror_symmetry.hpp"
#include "threed/surface_geometry.hpp"
#include "threed/tank_treading.hpp"
#include "threed/stiffness_multigrid.hpp"
#include "threed/traction_jump.hpp"
#include "threed/velocity_solver.hpp"

namespace bendcap::threed {

/// Wall time [s] of the parts of one velocity evaluation (for benchmarks and run summaries).
struct EvaluationTimings : SolveTimings {
  double loads = 0.0;  ///< geometry, tensions, bending: the traction jump
};

struct CapsuleEvaluation {
  MembraneLoads loads;
  Eigen::Matrix3Xd velocity;  ///< [3 x n] node velocities
  SolveReport solve{0, 0.0, true};  ///< GMRES for lambda != 1 (0 iterations for lambda = 1)
  EvaluationTimings timings;
};

class CapsuleModel {
 public:
  explicit CapsuleModel(const Params& params);
  // The quadrature workspace of solver_ points into its own BoundaryIntegral: a model stays where it
  // was built.
  CapsuleModel(const CapsuleModel&) = delete;
  CapsuleModel& operator=(const CapsuleModel&) = delete;

  const TriangleMesh& mesh() const { return mesh_; }
  Eigen::VectorXd initial_state() const;
  CapsuleEvaluation evaluate(const Eigen::VectorXd& state) const;
  /// The node velocities as a state derivative: the fluid velocity of evaluate(), or its normal
  /// part with discretization.node_motion = normal.
  Eigen::VectorXd velocity(const Eigen::VectorXd& state) const;
  /// The preconditioner of the implicit step's stage matrix I - gamma_dt J at `state`
  /// (common/time_integrators.hpp): with time.integrator = ros2 and the spectral operator the
  /// multigrid of threed/stiffness_multigrid.hpp, set up at the state and valid until the next
  /// call; empty (none) otherwise.
  LinearOperator stage_preconditioner(const Eigen::VectorXd& state, double gamma_dt) const;

  /// volume and area by quadrature on the curved elements; a = half the x extent, b = largest
  /// distance from the x-axis (over the nodes), D = |a - b| / (a + b).
  ShapeDiagnostics diagnostics(const Eigen::VectorXd& state) const;

  /// timeseries.csv: the shared columns of common/timeseries_columns.hpp, D_xy,theta_xy (section 6:
  /// the z = 0 trace), then
  /// tt_angle: the unwrapped polar angle [rad] about the trace centroid of the material point that
  /// starts on the x-axis at z = 0; tt_frequency: the reduced tank-treading frequency 4 pi / (k T)
  /// from the time T/2 the point took for its last half revolution (0 until it has made one; exact
  /// once the shape is stationary, by its symmetry under x -> -x); tt_frequency_orbit: the same
  /// frequency from the turn of every material point of the z = 0 trace since the last row
  /// (threed/orbit_frequency.hpp; exact for a stationary shape as the rows get closer; simple shear
  /// only, 0 otherwise and in the first row); gmres_iterations, gmres_residual of the
  /// last solve (lambda != 1; 0 otherwise). The mode amplitudes by the diagnostics rule on the curved
  /// elements. Rows must be requested in time order.
  std::vector<std::string> timeseries_columns() const;
  std::vector<double> timeseries_row(double t, const Eigen::VectorXd& state) const;
  /// snapshots/trace_z0_t<T>.csv, snapshots/loads_z0_t<T>.csv (threed/plane_loads.hpp: tensions
  /// and transverse shear at the nodes that start on z = 0) and, with output.vtk,
  /// snapshots/capsule_t<T>.vtu.
  void write_snapshot(const std::filesystem::path& dir, double t, const Eigen::VectorXd& state) const;

  static Eigen::Map<const Eigen::Matrix3Xd> as_nodes(const Eigen::VectorXd& state) {
    return {state.data(), 3, state.size() / 3};
  }

 private:
  Params params_;
  TriangleMesh mesh_;
  TractionJump mechanics_;  // from the node positions to the traction jump (3.9)
  MirrorSymmetry symmetry_;  // the targets of the boundary integrals (discretization.symmetry)
  std::vector<int> trace_nodes_;  // nodes that start on z = 0 (the loads_z0 snapshot, tt_frequency_orbit)
  std::vector<std::array<double, 6>> initial_area_elements_;  // per element and local node, at t = 0
  mutable TankTreadingRecorder tank_treading_;  // fed by timeseries_row, which comes in time order
  mutable VelocitySolver solver_;  // eq. (2.2), with its warm start and quadrature between states
  mutable std::optional<StiffnessMultigrid> multigrid_;  // with ros2 and the spectral operator: stage_preconditioner
  /// diagnostics() of the nodes from their samples by the kDiagnosticsOrder rule, which the
  /// timeseries row shares with the mode amplitudes.
  static ShapeDiagnostics diagnostics_of(const Eigen::Matrix3Xd& nodes, const SurfaceSamples& samples);
  mutable std::string refusal_;  // why the last evaluation was refused, or empty
  /// A refused evaluation: NaN velocities; records why in refusal_.
  CapsuleEvaluation refused(std::string why) const;

 public:
  // For the time loop's checkpoints and checks (common/time_loop.hpp).

  /// The mutable history: the velocity solver's (VelocitySolver::save: the past solves of the
  /// initial guess, the last solve, the quadrature layout), "tracked_angles" (t, angle pairs of
  /// the tt_angle rows), "last_row_plane" (t and the trace points of the last row, for
  /// tt_frequency_orbit).
  ModelHistory save_history() const;
  /// Restores save_history(); CheckpointError when it does not fit this mesh.
  void restore_history(const ModelHistory& history);
  /// "" or the first degenerate element: its area element at a node turned non-positive, or fell
  /// below kMinAreaRatio of its initial value.
  std::string state_trouble(const Eigen::VectorXd& state) const;
  /// "" or why the last evaluation failed: it was refused (a non-finite or folded stage state, or
  /// one whose quadrature exceeds LayerPotentials::within_budget) or its solve of eq. (2.2) did
  /// not converge (lambda != 1).
  std::string evaluation_trouble() const;
  /// An area element this much smaller than at t = 0 marks a degenerate element: the membranes
  /// here resist area change, so such a compression only happens in an element that is folding.
  static constexpr double kMinAreaRatio = 1e-4;
};

static_assert(Model<CapsuleModel>);  // the contract of the time loop, common/model.hpp
static_assert(StagePreconditioned<CapsuleModel>);  // the implicit step's preconditioner reaches the time loop

}  // namespace bendcap::threed
