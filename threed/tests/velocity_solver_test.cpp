// The velocity solver of eq. (2.2) at lambda != 1: GMRES on the second-kind equation, its initial guess.

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "common/gmres.hpp"
#include "threed/boundary_integral.hpp"
#include "threed/capsule_model.hpp"
#include "threed/mesh.hpp"
#include "threed/velocity_solver.hpp"

namespace bendcap::threed {
namespace {

/// The operator of eq. (2.2) at viscosity ratio lambda, u - (1 - lambda)/(1 + lambda) (1/4 pi) A u,
/// on the double layer A of `layers` (all nodes are targets).
LinearOperator second_kind_operator(const LayerPotentials& layers, double lambda) {
  const double c = (1.0 - lambda) / (1.0 + lambda) / (4.0 * std::numbers::pi);
  return [&layers, c](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return v - c * layers.double_layer(v.reshaped(3, v.size() / 3)).reshaped();
  };
}

TEST(VelocitySolver, GmresSolvesTheSecondKindEquationOfACapsuleWithViscosityRatioFive) {
  // u - (1 - lambda)/(1 + lambda) (1/4 pi) A u = rhs, eq. (2.2): the spectrum of A/(4 pi) lies in
  // [-1, 1], so the operator's eigenvalues lie in [1 - |c|, 1 + |c|] (c = -2/3) and GMRES converges
  // quickly.
  constexpr double kLambda = 5.0;
  constexpr int kMaxExpectedIterations = 30;
  ShapeParams shape;
  shape.axes = {1.0, 2.0, 3.0};
  const TriangleMesh mesh = capsule_mesh(shape, 2);
  const BoundaryIntegral integral(mesh);
  const LayerPotentials layers = integral.at(mesh.nodes);
  const LinearOperator L = second_kind_operator(layers, kLambda);
  Eigen::Matrix3Xd u_exact(3, mesh.node_count());  // a shear-like field
  u_exact.row(0) = mesh.nodes.row(1);
  u_exact.row(1).setZero();
  u_exact.row(2) = 0.5 * mesh.nodes.row(0);
  const Eigen::VectorXd rhs = L(u_exact.reshaped());
  Eigen::VectorXd u;
  const SolveReport report = gmres(L, rhs, u);
  RecordProperty("iterations", report.iterations);
  EXPECT_TRUE(report.converged);
  EXPECT_LT(report.iterations, kMaxExpectedIterations);
  // |u - u_exact| <= cond * residual: cond < 10 for these eigenvalues (within [1 - |c|, 1 + |c|]).
  EXPECT_LT((u - u_exact.reshaped()).cwiseAbs().maxCoeff(), 1e-9);
}

// A solver of lambda = 5 in shear on the level-2 1:2:2 spheroid, under a smooth load (radial,
// growing with the distance), for the initial-guess tests: the same operator, right-hand side and
// tolerance for every solver, so that only the guess differs.
struct ShearedSpheroid {
  Params params = [] {
    Params p;
    p.fluid.viscosity_ratio = 5.0;
    p.flow.kind = FlowKind::simple_shear;
    return p;
  }();
  TriangleMesh mesh = capsule_mesh(ShapeParams{}, 2);
  MirrorSymmetry symmetry{mesh, false};
  Eigen::Matrix3Xd df = mesh.nodes;
  /// Two smooth deformations: stretch along x and squeeze along y, and a shear.
  Eigen::Matrix3Xd stretch() const {
    Eigen::Matrix3Xd w = Eigen::Matrix3Xd::Zero(3, mesh.node_count());
    w.row(0) = mesh.nodes.row(0), w.row(1) = -mesh.nodes.row(1);
    return w;
  }
  Eigen::Matrix3Xd shear() const {
    Eigen::Matrix3Xd w = Eigen::Matrix3Xd::Zero(3, mesh.node_count());
    w.row(0) = 0.5 * mesh.nodes.row(1);
    return w;
  }
};

// The solve from the better guess takes at least two iterations fewer, and the two solutions agree:
// each is within kTolerance of the solution in residual, and the operator's condition number is
// below 3 (eigenvalues in [1 - 2/3, 1 + 2/3]), so they differ by a few kTolerance at most.
void expect_two_iterations_fewer(const VelocitySolver::Outcome& better, const VelocitySolver::Outcome& worse) {
  ASSERT_TRUE(better.solve.converged);
  ASSERT_TRUE(worse.solve.converged);
  ::testing::Test::RecordProperty("iterations_better_guess", better.solve.iterations);
  ::testing::Test::RecordProperty("iterations_worse_guess", worse.solve.iterations);
  EXPECT_LE(better.solve.iterations, worse.solve.iterations - 2);
  EXPECT_LE((better.at_targets - worse.at_targets).norm(), 10 * VelocitySolver::kTolerance * worse.at_targets.norm());
}

// States along a line, x_k = x_0 + k h w: the secant through the solutions at x_0 and x_1 predicts
// the velocity at x_2 to O(h^2), the last solution alone to O(h), so GMRES needs fewer iterations
// from the secant: at h = 1e-3 it starts about 1e-3 closer, and GMRES gains about a factor 10 per
// iteration here, so it saves at least 2.
TEST(VelocitySolver, SecantInitialGuessSavesIterationsAlongAPathOfStates) {
  const ShearedSpheroid c;
  const Eigen::Matrix3Xd w = c.stretch();
  constexpr double h = 1e-3;  // about one rkc stage of the figure-6 runs (dt = 0.02, ~7 stages, |u| ~ 1)
  const auto state = [&](int k) -> Eigen::Matrix3Xd { return c.mesh.nodes + (k * h) * w; };
  VelocitySolver along_the_path(c.mesh, c.params), from_the_last_state(c.mesh, c.params);
  along_the_path.solve(state(0), c.df, c.symmetry);
  along_the_path.solve(state(1), c.df, c.symmetry);
  from_the_last_state.solve(state(1), c.df, c.symmetry);
  const VelocitySolver::Outcome secant = along_the_path.solve(state(2), c.df, c.symmetry);
  const VelocitySolver::Outcome last = from_the_last_state.solve(state(2), c.df, c.symmetry);
  expect_two_iterations_fewer(secant, last);
}

// States whose steps turn, x_k = x_0 + h (k w_1 + k^2 w_2), as the stages of rkc combine the
// state with velocities of earlier stages: the step from x_3 to x_4 is not along the one before,
// so the secant through the last two solves misses an O(h) part of it. The least squares over the
// steps of four past solves, which span w_1 and w_2, holds the whole step: that guess is off by
// O(h^2) only (measured at h = 1e-4: 1e-7 of the solution, against 4e-5 for the secant; at 1e-3
// 1e-5 and 4e-4), and GMRES from it needs at least two iterations fewer (3 against 5).
TEST(VelocitySolver, GuessOverMorePastSolvesFollowsAPathThatTurns) {
  const ShearedSpheroid c;
  const Eigen::Matrix3Xd w1 = c.stretch(), w2 = c.shear();
  constexpr double h = 1e-4;
  const auto state = [&](int k) -> Eigen::Matrix3Xd { return c.mesh.nodes + (h * k) * w1 + (h * k * k) * w2; };
  VelocitySolver four_past(c.mesh, c.params), two_past(c.mesh, c.params);
  for (int k = 0; k < 4; ++k) four_past.solve(state(k), c.df, c.symmetry);
  for (int k = 2; k < 4; ++k) two_past.solve(state(k), c.df, c.symmetry);
  static_assert(VelocitySolver::kGuessSolves >= 4, "the four past solves are kept");
  const VelocitySolver::Outcome many = four_past.solve(state(4), c.df, c.symmetry);
  const VelocitySolver::Outcome secant = two_past.solve(state(4), c.df, c.symmetry);
  expect_two_iterations_fewer(many, secant);
}

// Along explicit steps near their stability limit, as rkc's stages are, the stiff bending modes
// of the load flip sign from one state to the next. The right-hand side (the single layer) carries
// them exactly at every state, and only the double layer's part K u of the solution, which K
// smooths, is extrapolated; the secant through the whole solutions extrapolates the flipping
// modes too. From the solver's guess GMRES needs fewer iterations than from the latter on the same
// operators and right-hand sides (the figure-6 runs at lambda = 5: 18 % fewer, docs/performance.md).
TEST(VelocitySolver, GuessFromTheDoubleLayersPartSavesIterationsAlongStiffSteps) {
  Params p;  // the 1:2:2 spheroid relaxing under bending, as in figure 2
  p.membrane.law = MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.fluid.viscosity_ratio = 5.0;
  p.discretization.level = 2;
  const CapsuleModel model(p);
  const BoundaryIntegral integral(model.mesh());
  // Euler steps of h rho = 1.6: the spectral radius rho at lambda = 5 is about a third of lambda =
  // 1's 324 (bending rates ~ l^3 / (2 (1 + lambda)) at high degree), so the stiffest modes change
  // by a factor of about -0.6 a step.
  constexpr double h = 0.015;
  constexpr int kSteps = 12;
  std::vector<Eigen::VectorXd> x{model.initial_state()}, u;
  int from_corrections = 0, from_solutions = 0;
  for (int k = 0; k < kSteps; ++k) {
    const CapsuleEvaluation e = model.evaluate(x[k]);
    ASSERT_TRUE(e.solve.converged);
    u.push_back(e.velocity.reshaped());
    x.push_back(x[k] + h * u[k]);
    if (k < 2) continue;
    from_corrections += e.solve.iterations;
    const LayerPotentials layers = integral.at(CapsuleModel::as_nodes(x[k]));
    const LinearOperator L = second_kind_operator(layers, p.fluid.viscosity_ratio);
    const Eigen::VectorXd step = x[k - 1] - x[k - 2];
    const double s = (x[k] - x[k - 1]).dot(step) / step.squaredNorm();
    Eigen::VectorXd guess = u[k - 1] + s * (u[k - 1] - u[k - 2]);
    const SolveReport r = gmres(L, L(u[k]), guess, GmresOptions{.tolerance = VelocitySolver::kTolerance});
    ASSERT_TRUE(r.converged);
    from_solutions += r.iterations;
  }
  RecordProperty("iterations_from_corrections", from_corrections);
  RecordProperty("iterations_from_solutions", from_solutions);
  EXPECT_LT(from_corrections, 0.9 * from_solutions) << from_corrections << " against " << from_solutions;
}

}  // namespace
}  // namespace bendcap::threed
