// Small-deformation relaxation rates of the l = 2 shape mode against linear theory
// (validation ladder, rung 2): a drop with surface tension, and a capsule with bending alone.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "axisym/capsule_model.hpp"
#include "common/time_integrators.hpp"

namespace bendcap::axisym {
namespace {

// Acceptance: rates within 0.5 % of theory. With eps = 1e-4 the nonlinear correction to the rate
// is O(eps) and the spectral discretisation with 32 elements is exact to ~1e-8: measured errors
// are 4e-5 to 7e-5, so the test holds them to 1e-3, where a wrong factor in any term would fail.
constexpr double kRateTol = 1e-3;

// Decay rate of D for a nearly spherical prolate spheroid (axes 1 + eps : 1 : 1), measured by
// fitting ln D(t) at two times.
double measured_rate(Params p, double t_end, int steps, IntegratorKind integrator) {
  p.shape.kind = ShapeKind::spheroid;
  p.shape.axes = {1.0 + 1e-4, 1.0, 1.0};
  p.discretization.elements = 32;
  const CapsuleModel model(p);
  Eigen::VectorXd y = model.initial_state();
  const double D0 = model.diagnostics(y).D;
  TimeStepper stepper(integrator);
  const double dt = t_end / steps;
  for (int s = 0; s < steps; ++s) stepper.advance(y, s * dt, dt, [&](double, const Eigen::VectorXd& state) { return model.velocity(state); });
  const double rate = -std::log(model.diagnostics(y).D / D0) / t_end;
  std::printf("    measured l = 2 rate %.8f (lambda = %g)\n", rate, p.fluid.viscosity_ratio);
  return rate;
}

// Drop: s = 40 (lambda + 1) / ((2 lambda + 3)(19 lambda + 16)) gamma / (mu a) (Taylor; Rallison 1984).
TEST(AxisymRelaxation, DropL2RateMatchesTheory) {
  for (double lambda : {1.0, 5.0}) {
    Params p;
    p.membrane.law = MembraneLawKind::none;
    p.membrane.surface_tension = 1.0;
    p.fluid.viscosity_ratio = lambda;
    const double theory = 40.0 * (lambda + 1.0) / ((2.0 * lambda + 3.0) * (19.0 * lambda + 16.0));
    const double rate = measured_rate(p, 1.0, 25, IntegratorKind::rk4);
    EXPECT_NEAR(rate / theory, 1.0, kRateTol) << "lambda = " << lambda << " rate " << rate << " theory " << theory;
  }
}

// Bending alone (E_s = 0, flat reference, law 4.6): the linear l = 2 rate from Lamb's solution,
// derived in docs/bending_mode_theory.md (normal AND tangential traction of the mode):
//   s_2 = 24 (7 lambda + 8) / ((2 lambda + 3)(19 lambda + 16)) kappa_B / (mu a^3),
// 72/35 at lambda = 1 and 344/481 at lambda = 5.
TEST(AxisymRelaxation, BendingL2RateMatchesLambTheory) {
  for (double lambda : {1.0, 5.0}) {
    Params p;
    p.membrane.law = MembraneLawKind::none;
    p.bending.modulus = 1.0;
    p.fluid.viscosity_ratio = lambda;
    const double theory = 24.0 * (7.0 * lambda + 8.0) / ((2.0 * lambda + 3.0) * (19.0 * lambda + 16.0));
    const double rate = measured_rate(p, 0.2, 50, IntegratorKind::rkc);  // stiff: RKC, error O(dt^2) ~ 1e-5
    EXPECT_NEAR(rate / theory, 1.0, kRateTol) << "lambda = " << lambda << " rate " << rate << " theory " << theory;
  }
}

// Bending and an isotropic tension together: the linear rates add (docs/bending_mode_theory.md, section 7).
TEST(AxisymRelaxation, BendingAndTensionRatesAdd) {
  Params p;
  p.membrane.law = MembraneLawKind::none;
  p.membrane.surface_tension = 2.0;
  p.bending.modulus = 1.0;
  const double theory = 72.0 / 35.0 + 2.0 * 16.0 / 35.0;
  const double rate = measured_rate(p, 0.2, 50, IntegratorKind::rkc);
  EXPECT_NEAR(rate / theory, 1.0, kRateTol) << "rate " << rate << " theory " << theory;
}

}  // namespace
}  // namespace bendcap::axisym
