#pragma once
// Eq. (2.2) on the 3D mesh (common/velocity_equation.hpp): the velocity of the membrane at the
// targets of the mirror symmetry from the traction jump. The quadrature of the boundary
// integrals (LayerPotentials) is rebuilt in place for every state; at lambda != 1 the double
// layer is solved for, matrix-free, by restarted GMRES or the paper's successive substitution,
// from the right-hand side plus an extrapolation of the double layer's part of the solution over
// the last solves (initial_guess). That state between evaluations is what a checkpoint must carry for a restart
// to continue bit for bit.

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <string>

#include "common/checkpoint.hpp"
#include "threed/parameters.hpp"
#include "common/velocity_equation.hpp"
#include "threed/boundary_integral.hpp"
#include "common/gmres.hpp"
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
  VelocitySolver(const TriangleMesh& mesh, const Params& params);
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

  /// The relative residual to which eq. (2.2) is solved at lambda != 1. 1e-8 changes the shear
  /// runs by less than 1e-8 in D_xy against 1e-10; 1e-6 lets the solve's error grow into a fold
  /// (docs/notes/gmres_deflation_measured.md).
  static constexpr double kTolerance = 1e-8;

  /// The solves the initial guess extrapolates from, the last ones of a run.
  static constexpr int kGuessSolves = 10;

  /// Into / from a model history: "guess_nodes" and "guess_corrections" (the past solves of the
  /// initial guess, most recent first: their states [3n each] and corrections [3T each], one after
  /// the other), "last_solve", "quadrature_layout_nodes" (the state the quadrature layout was built
  /// for). restore throws CheckpointError for a history that does not fit.
  void save(ModelHistory& history) const;
  void restore(const ModelHistory& history, const TriangleMesh& mesh, const MirrorSymmetry& symmetry);

 private:
  VelocityEquation equation_;
  FlowParams flow_;
  LinearSolverKind linear_solver_;
  BoundaryIntegral integral_;
  /// The initial guess of (I - K) u = rhs for the state `nodes` x: rhs + w, with w extrapolated
  /// from the corrections w_k = u_k - rhs_k = K u_k of the past solves (x_0, w_0 the last): the
  /// steps between their states, d_j = x_j - x_(j+1), combined by least squares into the step
  /// from x_0 to x, x - x_0 ~ sum_j a_j d_j, give w = w_0 + sum_j a_j (w_j - w_(j+1)) (a
  /// multisecant: with two past solves the secant along their step). w_0 while there is one,
  /// zero before the first. The right-hand side (the single layer) carries the stiff, mesh-scale
  /// part of the velocity, exact at every state; the double layer smooths, so the part that is
  /// extrapolated is smooth (18 % fewer iterations than the secant through the solutions
  /// themselves); the steps of rkc's stages are not on one line, and ten solves instead of two
  /// save a further 23 % (docs/performance.md, "Viscosity ratio").
  Eigen::VectorXd initial_guess(const Eigen::Matrix3Xd& nodes, const Eigen::Ref<const Eigen::VectorXd>& rhs) const;

  /// A past solve: its state [3 x n] and the correction u - rhs of its solution [3T].
  struct PastSolve {
    Eigen::Matrix3Xd nodes;
    Eigen::VectorXd correction;
  };
  std::optional<LayerPotentials> layers_;  // the quadrature of the last state, rebuilt in place
  std::deque<PastSolve> past_;             // most recent first, at most kGuessSolves
  SolveReport last_solve_{0, 0.0, true};
};

}  // namespace bendcap::threed
