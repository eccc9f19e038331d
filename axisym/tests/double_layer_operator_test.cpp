// The double-layer operator in factors (axisym/double_layer_operator.hpp) and the GMRES solve of
// eq. (2.2) at lambda != 1 built on it.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "axisym/boundary_integral.hpp"
#include "axisym/capsule_model.hpp"
#include "common/velocity_equation.hpp"

namespace bendcap::axisym {
namespace {

// The 1:2:2 spheroid of figure 2 under bending alone at lambda = 5, 32 elements, at its initial
// state, with a BoundaryIntegral of the model's settings.
class AxisymDoubleLayerOperator : public ::testing::Test {
 protected:
  static Params spheroid_params() {
    Params p;
    p.shape.axes = {1.0, 2.0, 2.0};
    p.membrane.law = MembraneLawKind::none;
    p.bending.modulus = 1.0;
    p.fluid.viscosity_ratio = 5.0;
    p.discretization.elements = 32;
    return p;
  }
  const Params p = spheroid_params();
  const CapsuleModel model{p};
  const MeridianBasis basis{p.discretization.elements, p.discretization.filter};
  const BoundaryIntegral integral{basis, p.discretization.quadrature_points, p.discretization.elliptic_integrals};
  const int n = basis.nodes();
  const Eigen::VectorXd state = model.initial_state();
};

// The factors applied one after the other and their product formed once differ by rounding only
// (about 1e-16 of |A| per term summed): the bound, 1e-12 |A|_max per entry of u, is far above that
// and far below any missing or misplaced term of the quadrature.
TEST_F(AxisymDoubleLayerOperator, AppliedInFactorsEqualsTheFormedMatrix) {
  const DoubleLayerOperator A = integral.double_layer(state.head(n), state.tail(n));
  ASSERT_EQ(A.size(), 2 * n);
  std::srand(3);
  const Eigen::VectorXd u = Eigen::VectorXd::Random(2 * n);
  const Eigen::MatrixXd dense = A.dense();
  const Eigen::VectorXd factored = A(u), formed = dense * u;
  EXPECT_LT((factored - formed).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff() * u.size());

  // A uniform translation along the axis is a rigid motion: A u = -4 pi u, exact by the
  // singularity subtraction of the x-column (the discretization error of PV int K = -4 pi I does
  // not enter).
  Eigen::VectorXd translation = Eigen::VectorXd::Zero(2 * n);
  translation.head(n).setOnes();
  EXPECT_LT((A(translation) + 4.0 * std::numbers::pi * translation).cwiseAbs().maxCoeff(), 1e-12);
}

// GMRES stops at the relative residual kSolveTolerance; the error is at most cond(I - cA) times it
// (in the 2-norm). The spectrum of A / (4 pi) lies in [-1, 1], so that of I - cA in [1/3, 5/3] at
// lambda = 5: cond about 5.
TEST_F(AxisymDoubleLayerOperator, GmresVelocityAgreesWithALuSolveOfTheFormedSystem) {
  const CapsuleEvaluation ev = model.evaluate(state);
  EXPECT_EQ(model.evaluation_trouble(), "");

  const VelocityEquation equation{p.fluid.viscosity, p.fluid.viscosity_ratio};
  const Eigen::VectorXd S = integral.single_layer(state.head(n), state.tail(n), ev.loads.df_x, ev.loads.df_sigma);
  Eigen::MatrixXd system = Eigen::MatrixXd::Identity(2 * n, 2 * n) -
                           equation.double_layer_factor() * integral.double_layer(state.head(n), state.tail(n)).dense();
  Eigen::VectorXd rhs = equation.right_hand_side(Eigen::VectorXd(Eigen::VectorXd::Zero(2 * n)), S);  // quiescent
  for (int pole : {n, 2 * n - 1}) {
    system.row(pole).setZero();
    system(pole, pole) = 1.0;
    rhs(pole) = 0.0;
  }
  const Eigen::VectorXd lu = system.partialPivLu().solve(rhs);
  const double scale = lu.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.1);  // the spheroid relaxes at a velocity of order one
  EXPECT_LT((ev.velocity - lu).cwiseAbs().maxCoeff(), 5.0 * CapsuleModel::kSolveTolerance * scale * std::sqrt(2.0 * n));
}

}  // namespace
}  // namespace bendcap::axisym
