// Time integrators: convergence orders and RKC stability on a stiff linear problem.

#include "common/time_integrators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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
      {IntegratorKind::euler, 1.0}, {IntegratorKind::rk2, 2.0}, {IntegratorKind::rk4, 4.0}, {IntegratorKind::rkc, 2.0}};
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

}  // namespace
}  // namespace bendcap
