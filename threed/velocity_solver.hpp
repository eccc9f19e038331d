#pragma once
// Eq. (2.2) on the 3D mesh (common/velocity_equation.hpp): the velocity of the membrane at the
// targets of the mirror symmetry from the traction jump. The quadrature of the boundary
// integrals (LayerPotentials) is rebuilt in place for every state; at lambda != 1 the double
// layer is solved for, matrix-free, by restarted GMRES or the paper's successive substitution,
// from the last solution as initial guess. That state between evaluations is what a checkpoint
// must carry for a restart to continue bit for bit.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "common/checkpoint.hpp"
#include "common/parameters.hpp"
#include "common/velocity_equation.hpp"
#include "threed/boundary_integral.hpp"
#include "threed/gmres.hpp"
#include "threed/mirror_symmetry.hpp"

namespace bendcap::threed {

/// Wall times of the parts of one solve [s].
struct SolveTimings {
  double quadrature = 0.0;    ///< the boundary-integral quadrature of the state (LayerPotentials)
  double single_layer = 0.0;  ///< the single-layer integral of the traction jump
  double solve = 0.0;         ///< lambda != 1: the second-kind equation (double layer in every iteration)
};

class VelocitySolver {
 public:
  /// The quadrature workspace points into the solver's BoundaryIntegral: a solver stays where it
  /// was built.
  VelocitySolver(const TriangleMesh& mesh, const RunParams& params);
  VelocitySolver(const VelocitySolver&) = delete;
  VelocitySolver& operator=(const VelocitySolver&) = delete;

  struct Outcome {
    Eigen::Matrix3Xd at_targets;       ///< [3 x T] velocities, in the order of symmetry.targets()
    SolveReport solve{0, 0.0, true};  ///< lambda != 1 (0 iterations for lambda = 1)
    std::string refusal;               ///< "" or why the state was refused (then no velocities)
    SolveTimings timings;
  };

  /// The velocity of the state `nodes` [3 x n] with traction jump df [3 x n].
  Outcome solve(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& df, const MirrorSymmetry& symmetry);

  /// The report of the last solve (converged and 0 iterations before the first).
  const SolveReport& last_solve() const { return last_solve_; }

  /// Into / from a model history: "last_velocity", "last_solve", "quadrature_layout_nodes" (the
  /// state the quadrature layout was built for). restore throws CheckpointError for a history
  /// that does not fit.
  void save(ModelHistory& history) const;
  void restore(const ModelHistory& history, const TriangleMesh& mesh, const MirrorSymmetry& symmetry);

 private:
  VelocityEquation equation_;
  FlowParams flow_;
  LinearSolverKind linear_solver_;
  BoundaryIntegral integral_;
  std::optional<LayerPotentials> layers_;  // the quadrature of the last state, rebuilt in place
  Eigen::VectorXd last_velocity_;          // the initial guess of the next solve
  SolveReport last_solve_{0, 0.0, true};
};

}  // namespace bendcap::threed
