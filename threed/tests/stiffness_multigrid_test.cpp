// The implicit step's preconditioner (threed/stiffness_multigrid.hpp) and the ros2 step it serves
// (common/time_integrators.hpp) on the figure-2 spheroid of [Pozrikidis2001], and ros2 in shear at
// a viscosity ratio of 5.

#include "threed/stiffness_multigrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/gmres.hpp"
#include "common/time_integrators.hpp"
#include "threed/capsule_model.hpp"
#include "threed/plane_trace.hpp"
#include "threed/tests/capsule_runs.hpp"
#include "threed/tests/observed_order.hpp"

namespace bendcap::threed {
namespace {

constexpr double kDt = 0.025;  // the figure-2 case's step
const double kGamma = 1.0 + 1.0 / std::sqrt(2.0);  // ROS2's

/// The figure-2 spheroid stepped by ros2 (the model sets up its preconditioner only then).
Params implicit_figure2(int level) {
  Params p = test::figure2_params(level);
  p.time.integrator = IntegratorKind::ros2;
  return p;
}

/// The state of `model` at t_end, stepped from its initial state by `kind` at steps of dt (ros2
/// with the model's stage preconditioner; tolerance > 0: ros2's sub-steps), and the evaluations.
struct Stepped {
  Eigen::VectorXd y;
  long evaluations;
};
Stepped step_to(const CapsuleModel& model, IntegratorKind kind, double t_end, double dt, double tolerance = 0.0) {
  Eigen::VectorXd y = model.initial_state();
  TimeStepper stepper(kind, tolerance);
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) {
    stepper.advance(y, s * dt, dt, [&](double, const Eigen::VectorXd& v) { return model.velocity(v); },
                    [&](const Eigen::VectorXd& v, double gamma_dt) { return model.stage_preconditioner(v, gamma_dt); });
    EXPECT_EQ(stepper.trouble(), "");
  }
  return {y, stepper.evaluations()};
}

SpectralMechanics figure2_mechanics(int level) {
  const TriangleMesh mesh = capsule_mesh(test::figure2_params(level).shape, level);
  return {unit_sphere_mesh(level).nodes, mesh.nodes, SpectralMechanics::default_degree(mesh.node_count()), 0.0};
}

TEST(StiffnessMultigrid, HalvesTheDegreeDownToTheCoarsestLevel) {
  const Params p = test::figure2_params(3);
  const SpectralMechanics fine = figure2_mechanics(3);
  const StiffnessMultigrid multigrid(fine, MembraneLaw::from_params(p.membrane), BendingLaw::from_params(p.bending), 1.0);
  EXPECT_EQ(multigrid.degrees(), (std::vector<int>{21, 10, 5}));
}

// At level 1 (degree 4) the finest level is the coarsest: the cycle is the dense solve of the
// stage matrix, so M (cycle r) = r. Both sides are one-sided differences of the loads with steps of
// 1e-7 relative, whose truncation error (about the step times the loads' second derivative over
// the first) bounds the agreement: 1e-5 relative.
TEST(StiffnessMultigrid, OneLevelIsTheExactInverseOfItsStageMatrix) {
  const Params p = test::figure2_params(1);
  const SpectralMechanics fine = figure2_mechanics(1);
  StiffnessMultigrid multigrid(fine, MembraneLaw::from_params(p.membrane), BendingLaw::from_params(p.bending), 1.0);
  ASSERT_EQ(multigrid.degrees(), std::vector<int>{4});
  multigrid.prepare(capsule_mesh(p.shape, 1).nodes, kGamma * kDt);
  std::srand(3);
  const Eigen::MatrixXd r = Eigen::MatrixXd::Random(25, 3);
  const Eigen::MatrixXd z = multigrid.cycle(r);
  EXPECT_LT((multigrid.stage_product(0, z) - r).norm(), 1e-5 * r.norm());
  EXPECT_GT((z - r).norm(), 0.1 * r.norm());  // the stage matrix is far from the identity here
}

// GMRES on the true stage matrix I - gamma dt J of the figure-2 spheroid at t = 0 (J v by
// differences of the velocity), to ros2's tolerance, for the velocity as right-hand side. Without
// a preconditioner the iterations grow about 3x a level (as rkc's stages do, with sqrt(rho)):
// measured 10 and 31 at levels 2 and 3 (96 at level 4). With the multigrid: 6 and 8 (7 at level
// 4); the bound 10 leaves room for the rounding of the differences, and the growth from level 2 to 3
// is asserted to stay below a third of the unpreconditioned one.
TEST(StiffnessMultigrid, KeepsTheStageIterationsOfTheFigure2SpheroidFromGrowingWithTheLevel) {
  std::vector<int> plain, preconditioned;
  for (const int level : {2, 3}) {
    const CapsuleModel model(implicit_figure2(level));
    const Eigen::VectorXd y = model.initial_state();
    const Eigen::VectorXd F = model.velocity(y);
    const LinearOperator A = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      if (v.norm() == 0.0) return v;
      const double eps = 1e-7 * y.norm() / v.norm();
      return v - kGamma * kDt * (model.velocity(Eigen::VectorXd(y + eps * v)) - F) / eps;
    };
    GmresOptions options;
    options.tolerance = TimeStepper::kStageTolerance;
    options.restart = options.max_iterations = TimeStepper::kStageIterations;
    Eigen::VectorXd x;
    const SolveReport bare = gmres(A, F, x, options);
    x.resize(0);
    const SolveReport cycled = gmres(A, F, x, options, model.stage_preconditioner(y, kGamma * kDt));
    ASSERT_TRUE(bare.converged && cycled.converged) << "level " << level;
    plain.push_back(bare.iterations);
    preconditioned.push_back(cycled.iterations);
  }
  RecordProperty("plain", std::to_string(plain[0]) + ", " + std::to_string(plain[1]));
  RecordProperty("preconditioned", std::to_string(preconditioned[0]) + ", " + std::to_string(preconditioned[1]));
  EXPECT_LE(preconditioned[1], 10);
  EXPECT_GE(plain[1], 3 * preconditioned[1]);
  EXPECT_LT(preconditioned[1] - preconditioned[0], (plain[1] - plain[0]) / 3);
}

// The figure-2 relaxation at level 2 by ros2, against rkc at dt = 0.001 on the same mesh: at the
// case's step a(0.25) is within the performance issue's 0.1 % (measured 0.068 %), and at an eighth
// of it within 1e-4 (measured 2.7e-5): the same solution. In between the error is not monotone in
// dt (-0.135 % at dt = 0.0125): it is made in the first steps, where the flat reference's stiff
// transient meets ROS2's stability function at dt |lambda| of order 1-10, and carried after. With
// sub-steps by the local error (tolerance 1e-4, one step of 0.25) the start takes short sub-steps
// and the rest long ones: within 1e-4 too (measured 6.8e-5; the error is about the tolerance), for
// fewer evaluations than the eighth step (measured 409 against 592).
TEST(StiffnessMultigrid, Ros2RelaxesTheFigure2SpheroidToTheConvergedShape) {
  const CapsuleModel model(implicit_figure2(2));
  struct Run {
    double a;
    long evaluations;
  };
  auto run = [&](IntegratorKind kind, double dt, double tolerance = 0.0) {
    const Stepped stepped = step_to(model, kind, 0.25, dt, tolerance);
    return Run{model.diagnostics(stepped.y).a, stepped.evaluations};
  };
  const double reference = run(IntegratorKind::rkc, 0.001).a;
  const Run at_case_step = run(IntegratorKind::ros2, kDt);
  const Run at_eighth = run(IntegratorKind::ros2, kDt / 8);
  const Run substeps = run(IntegratorKind::ros2, 0.25, 1e-4);
  auto error = [&](const Run& r) { return std::abs(r.a / reference - 1.0); };
  RecordProperty("relative_errors", std::to_string(error(at_case_step)) + ", " + std::to_string(error(at_eighth)) +
                                        ", " + std::to_string(error(substeps)));
  RecordProperty("evaluations", std::to_string(at_case_step.evaluations) + ", " + std::to_string(at_eighth.evaluations) +
                                    ", " + std::to_string(substeps.evaluations));
  EXPECT_LT(error(at_case_step), 1e-3);
  EXPECT_LT(error(at_eighth), 1e-4);
  EXPECT_LT(error(substeps), 1e-4);
  EXPECT_LT(substeps.evaluations, at_eighth.evaluations);
}

// The figure-6 capsule (sphere, law 4.5, G = 0.05, kappa_hat_B = 0.01, z = 0 symmetry) at level 2,
// lambda = 5, to kt = 0.5: D_xy by ros2 at dt = 0.05 / 2^k, k = 0-3, against rkc at dt = 0.005
// (within 4.5e-8 of rkc at 0.0025, twenty times below the finest ros2 error). At lambda != 1 each
// velocity is a GMRES solve to 1e-8, so ros2's products J v, differences of two velocities over a
// step of 1e-7 |y|, carry the solves' noise. The order stays second (measured 2.07 over the four
// steps, errors 8.9e-5 to 9.7e-7). As in figure 2, the error is made in the first steps, so the
// ratio between neighbouring steps ranges from 1.1 to 3.4 (at lambda = 1 from 1.8 to 4.1): the
// bound on the fitted order allows for that spread.
TEST(StiffnessMultigrid, Ros2ConvergesAtSecondOrderInShearAtViscosityRatioFive) {
  Params p;
  p.shape.kind = ShapeKind::sphere;
  p.membrane.law = MembraneLawKind::pozrikidis2001;
  p.membrane.elastic_modulus = 20.0;  // 1 / G
  p.bending.modulus = 0.2;            // kappa_hat_B E_s
  p.flow.kind = FlowKind::simple_shear;
  p.fluid.viscosity_ratio = 5.0;
  p.discretization.level = 2;
  p.discretization.symmetry = SymmetryKind::z0;
  constexpr double kTEnd = 0.5;
  const auto D_xy = [&p](IntegratorKind kind, double dt) {
    Params q = p;
    q.time.integrator = kind;
    const CapsuleModel model(q);
    const Stepped stepped = step_to(model, kind, kTEnd, dt);
    return trace_measures(z0_trace(model.mesh(), CapsuleModel::as_nodes(stepped.y))).D_xy;
  };
  const double reference = D_xy(IntegratorKind::rkc, 0.005);
  std::vector<int> halvings;
  std::vector<double> errors;
  for (int k = 0; k < 4; ++k) {
    halvings.push_back(k);
    errors.push_back(std::abs(D_xy(IntegratorKind::ros2, 0.05 / (1 << k)) - reference));
  }
  const double order = observed_order(halvings, errors);  // dt proportional to 2^-k
  RecordProperty("errors", std::to_string(errors[0]) + " ... " + std::to_string(errors[3]));
  RecordProperty("order", std::to_string(order));
  EXPECT_GT(order, 1.7);
  EXPECT_LT(errors[3], 2e-6);
}

}  // namespace
}  // namespace bendcap::threed
