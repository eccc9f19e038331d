// Time integrators: convergence orders, and the stability of RKC and ROS2 on stiff linear problems.

#include "common/time_integrators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace bendcap {
namespace {

// dy/dt = -y, y(0) = 1, to t = 1: error at dt and dt/2 gives the order.
double error_at(IntegratorKind kind, int steps) {
  Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
  TimeStepper stepper(kind);
  const double dt = 1.0 / steps;
  for (int s = 0; s < steps; ++s) stepper.advance(y, s * dt, dt, [](double, const Eigen::VectorXd& v) { return Eigen::VectorXd(-v); });
  return std::abs(y(0) - std::exp(-1.0));
}

TEST(TimeIntegrators, ConvergeAtTheirOrder) {
  const std::pair<IntegratorKind, double> cases[] = {
      {IntegratorKind::euler, 1.0}, {IntegratorKind::rk2, 2.0}, {IntegratorKind::rk4, 4.0}, {IntegratorKind::rkc, 2.0},
      {IntegratorKind::ros2, 2.0}};
  for (auto [kind, order] : cases) {
    const double measured = std::log2(error_at(kind, 20) / error_at(kind, 40));
    EXPECT_NEAR(measured, order, 0.15) << "integrator " << int(kind);
  }
}

// A stiff diagonal system with rates 1 .. 1e4 (a bending-like spectrum): at dt = 0.01 explicit
// RK4 (stable for dt rho < 2.8) blows up, RKC picks enough stages and follows the slow mode.
TEST(TimeIntegrators, RkcIsStableOnAStiffSpectrum) {
  const int n = 50;
  Eigen::VectorXd rates(n);
  for (int i = 0; i < n; ++i) rates(i) = std::pow(1e4, double(i) / (n - 1));
  auto rhs = [&](double, const Eigen::VectorXd& v) { return Eigen::VectorXd(-rates.cwiseProduct(v)); };
  const double dt = 0.01;
  Eigen::VectorXd y = Eigen::VectorXd::Ones(n);
  TimeStepper rkc(IntegratorKind::rkc);
  for (int s = 0; s < 100; ++s) rkc.advance(y, s * dt, dt, rhs);
  EXPECT_NEAR(y(0), std::exp(-1.0), 1e-4);
  EXPECT_LT(y.tail(n - 1).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_NEAR(rkc.spectral_radius(), 1.2e4, 0.05 * 1.2e4);  // 1.2 x the true radius
  EXPECT_GT(rkc.last_stages(), 10);
  EXPECT_LT(rkc.evaluations(), 100 * 20);  // far fewer than the ~36,000 RK4 evaluations a stable run needs

  Eigen::VectorXd z = Eigen::VectorXd::Ones(n);
  TimeStepper rk4(IntegratorKind::rk4);
  for (int s = 0; s < 10; ++s) rk4.advance(z, s * dt, dt, rhs);
  EXPECT_GT(z.cwiseAbs().maxCoeff(), 1e6);
}

// The same spectrum stiffening 21-fold over the run (rates (1 + 20 t) 1 .. 1e4, as a capsule's
// radius grows while it deforms): rho from the start, or refreshed every 25 steps, would be 6x
// too small by step 25 and the stiff modes would blow up; the adaptive refresh follows it.
TEST(TimeIntegrators, RkcFollowsAGrowingSpectralRadius) {
  const int n = 50;
  Eigen::VectorXd rates(n);
  for (int i = 0; i < n; ++i) rates(i) = std::pow(1e4, double(i) / (n - 1));
  auto rhs = [&](double t, const Eigen::VectorXd& v) { return Eigen::VectorXd(-(1.0 + 20.0 * t) * rates.cwiseProduct(v)); };
  const double dt = 0.01;
  Eigen::VectorXd y = Eigen::VectorXd::Ones(n);
  TimeStepper rkc(IntegratorKind::rkc);
  for (int s = 0; s < 100; ++s) rkc.advance(y, s * dt, dt, rhs);
  // y_0(t) = exp(-(t + 10 t^2)); second order at dt = 0.01 with the slow rate up to 21.
  EXPECT_NEAR(y(0) / std::exp(-11.0), 1.0, 0.02);
  EXPECT_LT(y.tail(n - 1).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(rkc.spectral_radius(), 1.2 * 2.1e5, 0.15 * 1.2 * 2.1e5);
  EXPECT_LT(rkc.evaluations(), 100 * 60);
}

// rates 1 .. 1e12 at dt = 0.01: rkc would need ~1.4e5 stages (the int of the stage count overflowed
// at larger ones). The step is refused, the state kept, and the message names the cure; the step
// that message allows is taken.
TEST(TimeIntegrators, RkcRefusesAStepBeyondItsStageLimit) {
  const Eigen::VectorXd rates = Eigen::VectorXd::LinSpaced(20, 0.0, 12.0).unaryExpr([](double e) { return std::pow(10.0, e); });
  auto rhs = [&](double, const Eigen::VectorXd& v) { return Eigen::VectorXd(-rates.cwiseProduct(v)); };
  Eigen::VectorXd y = Eigen::VectorXd::Ones(20);
  TimeStepper rkc(IntegratorKind::rkc);
  rkc.advance(y, 0.0, 0.01, rhs);
  EXPECT_EQ(y, Eigen::VectorXd::Ones(20));
  const std::string& why = rkc.trouble();
  EXPECT_NE(why.find("spectral radius estimate 1.2e+12 at dt = 0.01 needs"), std::string::npos) << why;
  EXPECT_NE(why.find("(at most 500)"), std::string::npos) << why;
  const std::size_t at = why.find("time.dt <= ");
  ASSERT_NE(at, std::string::npos) << why;
  const double dt_max = std::stod(why.substr(at + 11));
  rkc.advance(y, 0.0, dt_max, rhs);
  EXPECT_EQ(rkc.trouble(), "");
  EXPECT_LE(rkc.last_stages(), TimeStepper::kMaxStages);
  EXPECT_LT(y.cwiseAbs().maxCoeff(), 1.0);
}

// Rates 1 .. 1e8 at dt = 0.01 (dt rho = 1e6, where rkc would need ~1 200 stages), from a state
// with every mode at 1: ROS2, L-stable, damps the stiff modes either way. Unpreconditioned, a
// stage takes up to one GMRES iteration per distinct rate, and its relative residual is dominated
// by the stiff modes, so the first stages leave the slow mode 5e-3 off; with the exact inverse of
// the stage matrix as preconditioner, one iteration a stage (a step costs 2 + 2 evaluations) and
// the slow mode follows exp(-t) to its second-order error (~ dt^2 / 6 per unit time: 2e-5).
TEST(TimeIntegrators, Ros2IsLStableAndItsStagesTakeThePreconditionersIterations) {
  const int n = 30;
  const Eigen::VectorXd rates = Eigen::VectorXd::LinSpaced(n, 0.0, 8.0).unaryExpr([](double e) { return std::pow(10.0, e); });
  auto rhs = [&](double, const Eigen::VectorXd& v) { return Eigen::VectorXd(-rates.cwiseProduct(v)); };
  auto exact_inverse = [&](const Eigen::VectorXd&, double gamma_dt) -> LinearOperator {
    return [&rates, gamma_dt](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return v.cwiseQuotient((1.0 + gamma_dt * rates.array()).matrix());
    };
  };
  const double dt = 0.01;
  const int steps = 100;
  for (const bool preconditioned : {false, true}) {
    Eigen::VectorXd y = Eigen::VectorXd::Ones(n);
    TimeStepper ros2(IntegratorKind::ros2);
    for (int s = 0; s < steps; ++s) {
      if (preconditioned)
        ros2.advance(y, s * dt, dt, rhs, exact_inverse);
      else
        ros2.advance(y, s * dt, dt, rhs);
      ASSERT_EQ(ros2.trouble(), "");
    }
    // Modes 5 on (rates >= 24, exp(-24) = 4e-11 by t = 1): with exact stages ROS2's own damping
    // (measured 1.1e-10); unpreconditioned, what each stage's residual of 1e-3 leaves in them
    // (measured 4e-7 to 1.04e-6, depending on the build's floating-point contractions).
    const double stiff = y.tail(n - 5).cwiseAbs().maxCoeff();
    if (preconditioned) {
      EXPECT_LT(stiff, 1e-9);
      EXPECT_NEAR(y(0), std::exp(-1.0), 1e-4);
      EXPECT_EQ(ros2.evaluations(), 4L * steps);
    } else {
      EXPECT_LT(stiff, 1e-5);
      EXPECT_NEAR(y(0), std::exp(-1.0), 1e-2);
      EXPECT_GT(ros2.evaluations(), 10L * steps);
    }
  }
}

// 400 distinct rates over twelve decades, no preconditioner, from the state whose velocity is
// uniform (y_i = 1 / rate_i): GMRES would need about an iteration per rate and stops at
// kStageIterations with the residual near 0.5. The step is refused, the state kept, and the message
// names the cure.
TEST(TimeIntegrators, Ros2RefusesAStepWhoseStageSolveDoesNotConverge) {
  const int n = 400;
  const Eigen::VectorXd rates = Eigen::VectorXd::LinSpaced(n, 0.0, 12.0).unaryExpr([](double e) { return std::pow(10.0, e); });
  auto rhs = [&](double, const Eigen::VectorXd& v) { return Eigen::VectorXd(-rates.cwiseProduct(v)); };
  const Eigen::VectorXd start = rates.cwiseInverse();
  Eigen::VectorXd y = start;
  TimeStepper ros2(IntegratorKind::ros2);
  ros2.advance(y, 0.0, 0.01, rhs);
  EXPECT_EQ(y, start);
  const std::string& why = ros2.trouble();
  EXPECT_NE(why.find("ros2 step refused: stage 1's linear solve did not converge (200 GMRES iterations"), std::string::npos)
      << why;
  EXPECT_NE(why.find("a smaller time.dt"), std::string::npos) << why;
}

// The Prothero-Robinson problem u' = -lambda (u - g(tau)) + g'(tau), g = 2 + cos tau, tau' = 1
// (autonomous, as the capsule models are: the stepper's Jacobian has no df/dt term),
// lambda = 1e4, from u = 4: a transient of rate 1e4 and then the smooth g, the shape of a
// relaxation from a stiff start. In steps of dt = 0.5 to t = 2, ROS2 with a tolerance takes
// sub-steps: short ones through the transient, long ones after it; their number grows like
// tolerance^(-1/2) (the error estimate is O(h^2)), and the error at t = 2 stays within a small
// multiple of the tolerance.
struct SubstepRun {
  double error;
  long substeps;
  double first, last;  // the first and the last proposed sub-step
};
SubstepRun prothero_robinson(double tolerance) {
  const double lambda = 1e4;
  auto g = [](double tau) { return 2.0 + std::cos(tau); };
  auto rhs = [&](double, const Eigen::VectorXd& v) {
    return Eigen::Vector2d(-lambda * (v(0) - g(v(1))) - std::sin(v(1)), 1.0).eval();
  };
  Eigen::VectorXd y = Eigen::Vector2d(4.0, 0.0);
  TimeStepper ros2(IntegratorKind::ros2, tolerance);
  SubstepRun run{};
  run.first = 0.01 * y.norm() / rhs(0.0, y).norm();  // the stepper's starting guess: 0.01 |y| / |f(y)|
  for (int s = 0; s < 4; ++s) {
    ros2.advance(y, 0.5 * s, 0.5, rhs);
    EXPECT_EQ(ros2.trouble(), "");
  }
  run.error = std::abs(y(0) - g(2.0)) / g(2.0);  // the transient, e^(-2e4), is long gone
  run.substeps = ros2.substeps();
  run.last = ros2.substep();
  return run;
}

TEST(TimeIntegrators, Ros2SubstepsFollowTheTolerance) {
  const double tolerances[] = {1e-4, 1e-5, 1e-6};
  std::vector<SubstepRun> runs;
  for (double tol : tolerances) runs.push_back(prothero_robinson(tol));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    // A global error of a few local tolerances: the errors of the smooth part do not pile up,
    // because each step's error decays at the rate lambda.
    EXPECT_LT(runs[i].error, 3.0 * tolerances[i]) << "tolerance " << tolerances[i];
    EXPECT_GT(runs[i].last, 100.0 * runs[i].first) << "the sub-steps lengthen after the transient";
  }
  // Sub-steps ~ tolerance^(-1/2); the transient's few dozen, nearly the same at every tolerance,
  // flatten the slope a little.
  const double slope = std::log(double(runs[2].substeps) / runs[0].substeps) / std::log(1e-2);
  EXPECT_NEAR(slope, -0.5, 0.1) << runs[0].substeps << " and " << runs[2].substeps << " sub-steps";
}

// y' = y^2 from y = 1 blows up at t = 1: the sub-steps shrink towards it, and the step of dt = 2
// is refused there, not stepped over, with y as it was.
TEST(TimeIntegrators, Ros2RefusesAStepWhoseSubstepsVanish) {
  auto rhs = [](double, const Eigen::VectorXd& v) { return Eigen::VectorXd(v.cwiseProduct(v)); };
  Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
  TimeStepper ros2(IntegratorKind::ros2, 1e-4);
  ros2.advance(y, 0.0, 2.0, rhs);
  EXPECT_EQ(y(0), 1.0);
  const std::string& why = ros2.trouble();
  const std::string prefix = "ros2 step refused: its sub-steps shrank below 2e-08 at t = ";
  ASSERT_EQ(why.substr(0, prefix.size()), prefix) << why;
  EXPECT_NEAR(std::stod(why.substr(prefix.size())), 1.0, 1e-3) << why;  // ROS2's own blow-up lags a little
  EXPECT_NE(why.find("a larger time.tolerance"), std::string::npos) << why;
}

}  // namespace
}  // namespace bendcap
