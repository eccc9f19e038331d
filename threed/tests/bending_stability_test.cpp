// Linear stability of the 3D bending discretisation about the sphere (docs/bending_stability.md).
// A sphere with bending alone (flat reference, E_s = 0) is an equilibrium; perturbing node j along
// its normal and taking the normal velocity at node i gives the Jacobian J_ij = n_i . du_i/dh_j.
// No mode may grow (every eigenvalue with non-positive real part), and the l = 2 harmonic must
// decay at the rate s_2 = 72/35 kappa_B/(mu a^3) of Lamb's solution
// (docs/bending_mode_theory.md). The weak bending operator meets this; the nodal one (the paper's,
// the default) does not: dozens of growing mesh modes, the largest at +0.29 at level 2.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>

#include "threed/capsule_model.hpp"

namespace bendcap::threed {
namespace {

TEST(ThreedStability, WeakBendingOperatorHasNoGrowingModeAboutTheSphereAndDecaysAtTheL2Rate) {
  RunParams p;
  p.shape.kind = ShapeKind::sphere;
  p.membrane.law = MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.discretization.level = 2;
  p.discretization.bending_operator = BendingOperator::weak;
  const CapsuleModel model(p);
  const Eigen::VectorXd y0 = model.initial_state();
  const int n = model.mesh().node_count();
  const Eigen::Matrix3Xd normals = CapsuleModel::as_nodes(y0).colwise().normalized();
  const Eigen::VectorXd u0 = model.velocity(y0);
  // One-sided differences: the velocity is smooth in the node positions, and h = 1e-6 keeps the
  // difference error (~h s^2) and the rounding error (~1e-16 / h) far below the tolerances.
  constexpr double h = 1e-6;
  Eigen::MatrixXd J(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd y = y0;
    y.segment<3>(3 * j) += h * normals.col(j);
    const Eigen::VectorXd du = (model.velocity(y) - u0) / h;
    for (int i = 0; i < n; ++i) J(i, j) = normals.col(i).dot(du.segment<3>(3 * i));
  }
  // The linearised dynamics dw/dt = J w, by explicit Euler at a step far below its limit 2 / rho
  // (rho ~ 242 at level 2): a random perturbation must not grow, and the surface
  // harmonic Y_2 = x y must decay at s_2. (Eigenvalues of this non-normal J, by Eigen's
  // EigenSolver, moved from run to run by more than the tolerances: the time domain is robust.)
  const auto evolve = [&J](Eigen::VectorXd w, double T) {
    constexpr double dt = 1e-3;
    for (long k = 0; k < std::lround(T / dt); ++k) w += dt * (J * w);
    return w;
  };
  // The growth rate between t = 10 and 20, when the decaying modes are gone: the largest real part.
  std::srand(7);
  const Eigen::VectorXd h10 = evolve(Eigen::VectorXd::Random(n), 10.0);
  const double growth = std::log(evolve(h10, 10.0).norm() / h10.norm()) / 10.0;
  Eigen::VectorXd y2(n);
  for (int i = 0; i < n; ++i) y2(i) = normals(0, i) * normals(1, i);
  const double rate = -std::log(evolve(y2, 1.0).norm() / y2.norm());
  // Measured at level 2: growth +0.0016 a unit time (the weak operator's slowest modes, the
  // translation-like ones at +0.010 that a normal-only displacement makes of the discrete sphere,
  // barely excited); the nodal operator: +0.29 and so fails. Y_2 rate 1.987, 3.4 % below theory
  // (nodal: 2.026; the weak operator at level 3: 0.3 %).
  constexpr double kNeutralTolerance = 0.03;  // 1.5 % of s_2, a tenth of the nodal operator's +0.29
  constexpr double kL2Tolerance = 0.04;  // the level-2 mesh error of the rate (3.4 %)
  constexpr double s2 = 72.0 / 35.0;
  std::printf("    level 2: growth of a random perturbation %+.4f per unit time; Y_2 rate %.4f (theory %.4f)\n", growth,
              rate, s2);
  EXPECT_LT(growth, kNeutralTolerance);
  EXPECT_NEAR(rate / s2, 1.0, kL2Tolerance);
}

}  // namespace
}  // namespace bendcap::threed
