// Figure 2 of [Pozrikidis2001] with the axisymmetric solver: an oblate 1:2:2 spheroid and a
// biconcave disk relax under bending alone (E_s = 0, lambda = 1, flat reference) toward the
// sphere of equal volume; time in units of mu a_eq^3 / kappa_B.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "axisym/capsule_model.hpp"
#include "common/time_integrators.hpp"

namespace bendcap::axisym {
namespace {

Params figure2_params(ShapeKind shape, int elements) {
  Params p;
  p.shape.kind = shape;
  p.shape.axes = {1.0, 2.0, 2.0};
  p.membrane.law = MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.bending.law = BendingLawKind::zarda_reduced;  // the paper's axisymmetric form
  p.discretization.elements = elements;
  return p;
}

// Diagnostics at the requested times (RKC with fixed dt).
std::vector<ShapeDiagnostics> relax(const Params& p, double dt, const std::vector<double>& times) {
  const CapsuleModel model(p);
  Eigen::VectorXd y = model.initial_state();
  TimeStepper stepper(IntegratorKind::rkc);
  std::vector<ShapeDiagnostics> out;
  long step = 0;
  for (double t_out : times) {
    for (; step < std::lround(t_out / dt); ++step)
      stepper.advance(y, step * dt, dt, [&](double, const Eigen::VectorXd& s) { return model.velocity(s); });
    out.push_back(model.diagnostics(y));
  }
  return out;
}

// Relaxation toward the sphere: D falls monotonically at the figure-2 times, volume is kept to
// < 0.01 % (the paper's bound; RKC at dt = 1e-3 keeps it to ~1e-6).
TEST(AxisymFigure2, SpheroidAndBiconcaveRelaxTowardTheSphereKeepingVolume) {
  const double volume = 4.0 * M_PI / 3.0;
  for (ShapeKind shape : {ShapeKind::spheroid, ShapeKind::biconcave}) {
    const std::vector<ShapeDiagnostics> d = relax(figure2_params(shape, 24), 1e-3, {0.0, 0.25, 0.5, 0.75});
    for (size_t i = 1; i < d.size(); ++i) {
      EXPECT_LT(d[i].D, d[i - 1].D) << "D must fall, step " << i;
      EXPECT_LT(std::abs(d[i].volume / volume - 1.0), 1e-4);
    }
    EXPECT_LT(d.back().D, 0.35 * d.front().D);
  }
}

// Spatial convergence: a(t = 0.1) of the spheroid against a 32-element reference; the spectral
// meridian converges geometrically (measured: errors 1e-4, 2e-5, 1e-6 at 12, 16, 20 elements),
// so each step of 4 elements must gain at least a factor 3.
TEST(AxisymFigure2, SpheroidConvergesGeometricallyWithElements) {
  const double dt = 2.5e-4;
  const double reference = relax(figure2_params(ShapeKind::spheroid, 32), dt, {0.1}).back().a;
  std::vector<double> error;
  for (int n : {12, 16, 20}) error.push_back(std::abs(relax(figure2_params(ShapeKind::spheroid, n), dt, {0.1}).back().a - reference));
  EXPECT_GT(error[0], 3.0 * error[1]);
  EXPECT_GT(error[1], 3.0 * error[2]);
  EXPECT_LT(error[2], 1e-5);
}

// Long run (label slow): both shapes reach the sphere, a = b = a_eq, which the paper's 3D code
// could not follow (numerical instability at late times).
TEST(AxisymFigure2Slow, ShapesReachTheEquilibriumSphere) {
  for (ShapeKind shape : {ShapeKind::spheroid, ShapeKind::biconcave}) {
    const ShapeDiagnostics d = relax(figure2_params(shape, 32), 2e-3, {4.0}).back();
    EXPECT_LT(d.D, 1e-4);
    EXPECT_NEAR(d.a, 1.0, 1e-4);
    EXPECT_NEAR(d.b, 1.0, 1e-4);
    EXPECT_LT(std::abs(d.volume / (4.0 * M_PI / 3.0) - 1.0), 1e-4);
  }
}

}  // namespace
}  // namespace bendcap::axisym
