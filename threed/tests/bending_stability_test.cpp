// Linear stability of the 3D bending discretisation about the sphere (docs/bending_stability.md).
// A sphere with bending alone (flat reference, E_s = 0) is an equilibrium; perturbing node j along
// its normal and taking the normal velocity at node i gives the Jacobian J_ij = n_i . du_i/dh_j.
// No mode may grow (every eigenvalue with non-positive real part), and the l = 2 harmonic must
// decay at the rate s_2 = 72/35 kappa_B/(mu a^3) of Lamb's solution
// (docs/bending_mode_theory.md). The weak and spectral bending operators meet this; the nodal one
// (the paper's, the default) does not: dozens of growing mesh modes, the largest at +0.29 at level 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "common/mode_theory.hpp"
#include "common/time_integrators.hpp"
#include "threed/capsule_model.hpp"
#include "threed/linear_stability.hpp"
#include "threed/surface_geometry.hpp"
#include "threed/tests/capsule_runs.hpp"

namespace bendcap::threed {
namespace {

// The sphere with bending alone (flat reference, E_s = 0, lambda = 1) at a level and operator.
Params bending_sphere(int level, BendingOperator op) {
  Params p;
  p.shape.kind = ShapeKind::sphere;
  p.membrane.law = MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.discretization.level = level;
  p.discretization.bending_operator = op;
  return p;
}

TEST(ThreedStability, WeakBendingOperatorHasNoGrowingModeAboutTheSphereAndDecaysAtTheL2Rate) {
  const CapsuleModel model(bending_sphere(2, BendingOperator::weak));
  const Eigen::MatrixXd J = normal_jacobian(model);
  const int n = model.mesh().node_count();
  const Eigen::Matrix3Xd normals = CapsuleModel::as_nodes(model.initial_state()).colwise().normalized();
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
  // Measured at level 2: growth +0.019 a unit time (the weak operator's slowest, near-neutral
  // modes); the nodal operator: +0.29 and so fails. Y_2 rate 1.910, 7.1 % below theory (nodal:
  // 2.026); at level 3 the l = 2 decay of data/cases/threed/bending_l2.toml with this operator
  // runs at 2.016 between t = 0.2 and 0.6 (2.0 % below).
  constexpr double kNeutralTolerance = 0.03;  // 1.5 % of s_2, a tenth of the nodal operator's +0.29
  constexpr double kL2Tolerance = 0.09;  // the level-2 mesh error of the rate (7.1 %)
  const double s2 = lamb_bending_rate(2);
  std::printf("    level 2: growth of a random perturbation %+.4f per unit time; Y_2 rate %.4f (theory %.4f)\n", growth,
              rate, s2);
  EXPECT_LT(growth, kNeutralTolerance);
  EXPECT_NEAR(rate / s2, 1.0, kL2Tolerance);
}

// The spectral operator about the sphere: no eigenvalue of the linearised normal dynamics with a
// real part above +1e-3 (the modes above the series' degree carry no load: eigenvalue 0), and the
// zonal modes l = 2, 3, 4 decay at Lamb's rates (Rayleigh quotients, exact for eigenvectors).
// The same criterion fails for the paper's node-wise operator, whose largest real part is positive
// and of order one (asserted, so that the test can tell the two apart).
TEST(ThreedStability, SpectralOperatorHasNoGrowingModeAboutTheSphereAndLambsRates) {
  constexpr double kMaxRealPart = 1e-3;  // kappa_B / (mu a^3): the acceptance bound of a neutral mode
  const auto rightmost = [](const Eigen::MatrixXd& J) {
    return Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues().real().maxCoeff();
  };
  const CapsuleModel model(bending_sphere(2, BendingOperator::spectral));
  const Eigen::MatrixXd J = normal_jacobian(model);
  const double spectral_max = rightmost(J);
  const double nodal_max = rightmost(normal_jacobian(CapsuleModel(bending_sphere(2, BendingOperator::nodal))));
  std::printf("    level 2: largest real part spectral %+.2e, nodal %+.3f\n", spectral_max, nodal_max);
  EXPECT_LT(spectral_max, kMaxRealPart);
  EXPECT_GT(nodal_max, 100 * kMaxRealPart);
  const Eigen::Matrix3Xd normals = CapsuleModel::as_nodes(model.initial_state()).colwise().normalized();
  // Level 2 (degree 10): the l = 2..4 rates within 1.5 % (the boundary-element error of level 2).
  constexpr double kRateTolerance = 0.015;
  for (int l = 2; l <= 4; ++l) {
    const Eigen::VectorXd w = zonal_harmonic(normals, l);
    const double rate = -w.dot(J * w) / w.squaredNorm();
    std::printf("    l = %d: rate %.4f, Lamb %.4f (%+.2f %%)\n", l, rate, lamb_bending_rate(l),
                100 * (rate / lamb_bending_rate(l) - 1));
    EXPECT_NEAR(rate / lamb_bending_rate(l), 1.0, kRateTolerance) << "l = " << l;
  }
}

// The elastic operator alone (law (4.5), E_s = 1, material node motion) about its reference
// sphere, with every node displacement component: the full 3n x 3n Jacobian of the velocities. No
// eigenvalue with a real part above +1e-3 E_s/(mu a) with the spectral operator (its tensions are
// the Galerkin projection of a hyperelastic law, symmetric, against the symmetric single layer);
// the node-wise operator has growing modes.
TEST(ThreedStability, SpectralElasticOperatorHasNoGrowingModeAboutTheSphere) {
  const auto rightmost = [](BendingOperator op) {
    Params p;
    p.shape.kind = ShapeKind::sphere;
    p.membrane.law = MembraneLawKind::pozrikidis2001;
    p.membrane.elastic_modulus = 1.0;
    p.discretization.level = 2;
    p.discretization.bending_operator = op;
    return Eigen::EigenSolver<Eigen::MatrixXd>(velocity_jacobian(CapsuleModel(p)), false).eigenvalues().real().maxCoeff();
  };
  constexpr double kMaxRealPart = 1e-3;  // E_s / (mu a)
  const double spectral_max = rightmost(BendingOperator::spectral), nodal_max = rightmost(BendingOperator::nodal);
  std::printf("    law (4.5), level 2: largest real part spectral %+.2e, nodal %+.3e\n", spectral_max, nodal_max);
  EXPECT_LT(spectral_max, kMaxRealPart);
  EXPECT_GT(nodal_max, kMaxRealPart);  // measured +1.7e-3 at level 2, growing with the level
}

// Away from an equilibrium: the figure-2 spheroid (1:2:2, bending alone, flat reference, lambda =
// 1) at t = 0, the full velocity Jacobian frozen there. Its rightmost eigenvalue is a growth rate
// of the spheroid's rim (highest curvature), positive and resolved from below as the mesh refines:
// +3.46, +6.53, +7.32 at levels 2, 3, 4 (the level-4 estimate still rising at the end of its
// integration). When 2 kappa_m was projected onto the series' degree L before its gradient was
// taken, a tangential displacement of degree L lost the part of t . grad(2 kappa_m) above L, and a
// mesh mode spread over the whole surface outgrew the rim: +5.28, +8.66, +16.95 at levels 2, 3, 4,
// a rate proportional to L, of the discretisation rather than the capsule (docs/bending_stability.md).
// The rate by integrating dw/dt = J w (J w by differences of the velocity) with rkc from a fixed
// random start to t = 1: measured +6.25 at level 3 (the old projection: +8.53); the bound is the
// level-4 value, which a resolved rim mode approaches from below and the old mesh mode overshot.
TEST(ThreedStability, SpectralOperatorHasNoMeshModeAtTheFigure2Spheroid) {
  const CapsuleModel model(test::figure2_params(3));
  const Eigen::VectorXd x0 = model.initial_state(), u0 = model.velocity(x0);
  const double step = 1e-7 * x0.norm();
  const auto jacobian_times = [&](double, const Eigen::VectorXd& w) -> Eigen::VectorXd {
    return (model.velocity(x0 + (step / w.norm()) * w) - u0) * (w.norm() / step);
  };
  std::srand(7);
  Eigen::VectorXd w = Eigen::VectorXd::Random(x0.size()).normalized();
  TimeStepper stepper(IntegratorKind::rkc);
  constexpr double dt = 0.01;
  double rate = 0.0;
  for (int s = 0; s < 100; ++s) {
    stepper.advance(w, s * dt, dt, jacobian_times);
    rate = std::log(w.norm()) / dt;
    w.normalize();
  }
  std::printf("    level 3: growth rate at the spheroid %+.3f (%ld evaluations)\n", rate, stepper.evaluations());
  constexpr double kLevel4Rate = 7.3;
  EXPECT_GT(rate, 0.0);  // the rim's growth is physical at this state; the estimate must see it
  EXPECT_LT(rate, kLevel4Rate);
}

// Far from the sphere: the figure-2 spheroid of [Pozrikidis2001] (1:2:2, bending alone, flat
// reference), which the nodal operator folds at t ~ 1.2 at level 3, relaxes with the weak operator
// to the sphere at t = 3 (level 3, z = 0 symmetry, rkc dt = 0.025). Measured at t = 3: a = 1.0027,
// b = 1.0018, D = 4.5e-4, volume change -6.5e-4 (the full capsule: the same to 1e-4, volume
// -7.2e-4); axisym (data/cases/axisym/fig2_spheroid.toml, dt = 0.01): 0.99933, 1.00030, 4.8e-4.
TEST(ThreedStabilitySlow, WeakOperatorCarriesTheFigure2SpheroidToTheSphere) {
  Params p = test::figure2_params(3);
  p.discretization.symmetry = SymmetryKind::z0;
  p.discretization.bending_operator = BendingOperator::weak;
  const CapsuleModel model(p);
  Eigen::VectorXd y = model.initial_state();
  const double v0 = enclosed_volume(model.mesh(), CapsuleModel::as_nodes(y));
  TimeStepper stepper(IntegratorKind::rkc);
  constexpr double dt = 0.025;
  for (int s = 0; s < 120; ++s) {
    stepper.advance(y, s * dt, dt, [&](double, const Eigen::VectorXd& v) { return model.velocity(v); });
    ASSERT_EQ(model.state_trouble(y), "") << "t = " << (s + 1) * dt;
  }
  const Eigen::Matrix3Xd x = CapsuleModel::as_nodes(y);
  const double a = 0.5 * (x.row(0).maxCoeff() - x.row(0).minCoeff());
  const double b = x.bottomRows<2>().colwise().norm().maxCoeff();
  const double D = std::abs(a - b) / (a + b);
  const double dv = enclosed_volume(model.mesh(), x) / v0 - 1.0;
  std::printf("    t = 3: a %.5f, b %.5f, D %.2e, volume change %+.2e\n", a, b, D, dv);
  // From D = 0.33 at t = 0; the tolerances are about twice the level-3 offsets measured.
  EXPECT_NEAR(a, 1.0, 0.006);
  EXPECT_NEAR(b, 1.0, 0.006);
  EXPECT_LT(D, 1e-3);
  EXPECT_LT(std::abs(dv), 1.5e-3);
}

// The stiffest run of figure 3 (G = 0.2, kappa_hat = 0.15, level 3, z = 0, rkc dt = 0.02, material
// node motion) to kt = 5 with an operator and a number of smoothing sweeps: D_xy at kt = 4 and 5
// and the volume change. Asserts that no element degenerates on the way.
struct StiffShearRun {
  double D_at_4 = 0.0, D_at_5 = 0.0, volume_change = 0.0;
};
StiffShearRun stiffest_figure3_run(BendingOperator op, int smoothing) {
  Params p;
  p.shape.kind = ShapeKind::sphere;
  p.membrane.law = MembraneLawKind::pozrikidis2001;
  p.membrane.elastic_modulus = 5.0;  // G = 0.2
  p.bending.modulus = 0.75;          // kappa_hat = 0.15
  p.flow.kind = FlowKind::simple_shear;
  p.discretization.level = 3;
  p.discretization.symmetry = SymmetryKind::z0;
  p.discretization.bending_operator = op;
  p.discretization.load_smoothing = smoothing;
  const CapsuleModel model(p);
  Eigen::VectorXd y = model.initial_state();
  const double v0 = enclosed_volume(model.mesh(), CapsuleModel::as_nodes(y));
  TimeStepper stepper(IntegratorKind::rkc);
  constexpr double dt = 0.02;
  StiffShearRun run;
  const std::vector<std::string> columns = model.timeseries_columns();
  const auto D_xy = std::find(columns.begin(), columns.end(), "D_xy") - columns.begin();
  if (D_xy == std::ssize(columns)) {
    ADD_FAILURE() << "no D_xy column";
    return run;
  }
  for (int s = 0; s < 250; ++s) {
    stepper.advance(y, s * dt, dt, [&](double, const Eigen::VectorXd& v) { return model.velocity(v); });
    EXPECT_EQ(model.state_trouble(y), "") << "kt = " << (s + 1) * dt;
    if (!model.state_trouble(y).empty()) return run;
    if (s + 1 == 200) run.D_at_4 = model.timeseries_row((s + 1) * dt, y)[D_xy];
  }
  run.D_at_5 = model.timeseries_row(5.0, y)[D_xy];
  run.volume_change = enclosed_volume(model.mesh(), CapsuleModel::as_nodes(y)) / v0 - 1.0;
  std::printf("    D_xy %.4f at kt = 4, %.4f at kt = 5; volume change %+.2e\n", run.D_at_4, run.D_at_5, run.volume_change);
  return run;
}

// With the paper's scheme the mesh modes fold an element at kt = 4.08; one sweep of load
// smoothing keeps the run stationary to kt = 5 (and 8, measured). Measured: D_xy 0.2658, 0.2653 at
// kt = 4, 5; volume change 3.5e-5 at kt = 5.
TEST(ThreedStabilitySlow, LoadSmoothingCarriesTheStiffestFigure3RunPastItsFold) {
  const StiffShearRun run = stiffest_figure3_run(BendingOperator::nodal, 1);
  EXPECT_NEAR(run.D_at_5, run.D_at_4, 0.002);  // stationary (the unsmoothed run moves by 0.006 from kt = 2 to 3)
  EXPECT_NEAR(run.D_at_5, 0.266, 0.01);        // the stationary value, 0.2647-0.2668 from kt = 4 to 10
  EXPECT_LT(std::abs(run.volume_change), 2e-4);
}

// The spectral operator needs no smoothing: stationary to kt = 5 (kt = 20 in the suite
// spectral-stability). Measured: D_xy 0.2632, 0.2632 at kt = 4, 5 (the smoothed node-wise run:
// 0.2655); volume change 2.0e-5.
TEST(ThreedStabilitySlow, SpectralOperatorCarriesTheStiffestFigure3RunWithoutSmoothing) {
  const StiffShearRun run = stiffest_figure3_run(BendingOperator::spectral, 0);
  EXPECT_NEAR(run.D_at_5, run.D_at_4, 5e-4);  // stationary: it moves by 3e-5 from kt = 5 to 10
  EXPECT_NEAR(run.D_at_5, 0.2632, 0.002);
  EXPECT_LT(std::abs(run.volume_change), 1e-4);
}

}  // namespace
}  // namespace bendcap::threed
