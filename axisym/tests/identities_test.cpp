// Identities of the axisymmetric boundary-integral formulation (validation ladder, rung 1).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "axisym/capsule_model.hpp"
#include "common/quadrature.hpp"
#include "common/reference_shapes.hpp"
#include "axisym/ring_kernels.hpp"

namespace bendcap::axisym {
namespace {

Params sphere_params(double lambda) {
  Params p;
  p.shape.kind = ShapeKind::sphere;
  p.membrane.law = MembraneLawKind::none;
  p.fluid.viscosity_ratio = lambda;
  p.discretization.elements = 32;
  return p;
}

// The velocity scale of a unit tension on a unit sphere is gamma / mu = 1; the acceptance bound
// is |u| < 1e-8 relative (the single layer of n over a closed surface vanishes: int G.n dS = 0).
constexpr double kStillTol = 1e-8;

TEST(AxisymIdentities, SphereUnderUniformTensionDoesNotMove) {
  for (double lambda : {1.0, 5.0}) {
    Params p = sphere_params(lambda);
    p.membrane.surface_tension = 1.0;
    const CapsuleModel model(p);
    const CapsuleEvaluation ev = model.evaluate(model.initial_state());
    EXPECT_NEAR(ev.loads.df_n.mean(), 2.0, 1e-12);  // Laplace: Delta f = 2 gamma kappa_m n
    EXPECT_LT(ev.velocity.cwiseAbs().maxCoeff(), kStillTol) << "lambda = " << lambda;
  }
}

TEST(AxisymIdentities, SphereUnderUniformElasticTensionDoesNotMove) {
  // A uniformly inflated sphere (radius 1 against a reference of radius 1/1.1) with law (4.5):
  // isotropic tension, so Delta f is normal and uniform.
  Params p = sphere_params(1.0);
  p.membrane.law = MembraneLawKind::pozrikidis2001;
  p.membrane.elastic_modulus = 1.0;
  const CapsuleModel model(p);
  const Eigen::VectorXd inflated = 1.1 * model.initial_state();
  const CapsuleEvaluation ev = model.evaluate(inflated);
  EXPECT_GT(ev.loads.tau_s.minCoeff(), 0.1);
  EXPECT_LT((ev.loads.tau_s - ev.loads.tau_phi).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(ev.velocity.cwiseAbs().maxCoeff(), kStillTol * ev.loads.df_n.maxCoeff());
}

TEST(AxisymIdentities, SphereWithBendingAloneDoesNotMove) {
  for (BendingLawKind law : {BendingLawKind::cartesian, BendingLawKind::zarda, BendingLawKind::zarda_reduced}) {
    Params p = sphere_params(1.0);
    p.bending.modulus = 1.0;
    p.bending.law = law;
    const CapsuleModel model(p);
    const CapsuleEvaluation ev = model.evaluate(model.initial_state());
    // Uniform moments m = kappa_B / a, no transverse shear, no traction jump.
    EXPECT_LT(ev.loads.q.cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(ev.velocity.cwiseAbs().maxCoeff(), kStillTol);
  }
}

// PV int D_{a x} dl = -4 pi delta_{a x}: the double layer of a translation along the axis, for
// targets on non-spherical meridians, by direct composite Gauss quadrature of the ring kernel
// (bounded at the target) on both sides of the target. 1e-7: the kernel's kink at the target
// limits the composite rule to ~h^2 with h ~ 1e-4.
TEST(AxisymIdentities, DoubleLayerReproducesAxialTranslation) {
  ShapeParams spheroid;
  spheroid.kind = ShapeKind::spheroid;
  spheroid.axes = {1.0, 2.0, 2.0};
  ShapeParams biconcave;
  biconcave.kind = ShapeKind::biconcave;
  const QuadratureRule rule = gauss_legendre_unit(8);
  for (const ShapeParams& params : {spheroid, biconcave}) {
    const ReferenceShape shape(params);
    auto point = [&](double t) { return shape.meridian(t); };
    auto normal = [&](double t) {
      const double h = 1e-6;
      const Eigen::Vector2d tangent = (point(t + h) - point(t - h)).normalized();
      return Eigen::Vector2d(-tangent(1), tangent(0));
    };
    for (double theta0 : {0.4, 1.3, 2.6}) {
      const Eigen::Vector2d x0 = point(theta0);
      Eigen::Vector2d integral = Eigen::Vector2d::Zero();
      for (auto [lo, hi] : {std::pair{0.0, theta0}, std::pair{theta0, std::numbers::pi}}) {
        const int parts = 4000;
        for (int k = 0; k < parts; ++k) {
          const double a = lo + (hi - lo) * k / parts, b = lo + (hi - lo) * (k + 1) / parts;
          for (int i = 0; i < rule.size(); ++i) {
            const double t = a + (b - a) * rule.nodes[i];
            const double ds = (point(t + 1e-6) - point(t - 1e-6)).norm() / 2e-6;
            integral += (b - a) * rule.weights[i] * ds * ring_double_layer(x0, point(t), normal(t)).col(0);
          }
        }
      }
      EXPECT_NEAR(integral(0), -4.0 * std::numbers::pi, 1e-6) << "theta0 = " << theta0;
      EXPECT_NEAR(integral(1), 0.0, 1e-6) << "theta0 = " << theta0;
    }
  }
}

TEST(AxisymGeometry, SpheroidCurvaturesAreSpectrallyAccurateIncludingPoles) {
  Params p;
  p.shape.kind = ShapeKind::spheroid;
  p.shape.axes = {1.0, 2.0, 2.0};
  p.bending.modulus = 1.0;
  p.membrane.law = MembraneLawKind::none;
  p.discretization.elements = 32;
  const CapsuleModel model(p);
  const MeridianGeometry g = model.evaluate(model.initial_state()).geometry;
  // x = -A cos t, sigma = B sin t: kappa_s = A B / (A^2 sin^2 + B^2 cos^2)^{3/2},
  // kappa_phi = A / (B (A^2 sin^2 + B^2 cos^2)^{1/2}).
  const double A = 1.0 / std::cbrt(4.0), B = 2.0 / std::cbrt(4.0);
  for (int j = 0; j <= 32; ++j) {
    const double t = std::numbers::pi * j / 32;
    const double q = A * A * std::sin(t) * std::sin(t) + B * B * std::cos(t) * std::cos(t);
    EXPECT_NEAR(g.kappa_s(j), A * B / std::pow(q, 1.5), 1e-9) << "j = " << j;
    EXPECT_NEAR(g.kappa_phi(j), A / (B * std::sqrt(q)), 1e-9) << "j = " << j;
  }
}

TEST(AxisymGeometry, VolumeAndAreaOfASpheroidAreExact) {
  Params p;
  p.shape.kind = ShapeKind::spheroid;
  p.shape.axes = {1.0, 2.0, 2.0};
  p.discretization.elements = 32;
  const CapsuleModel model(p);
  const ShapeDiagnostics d = model.diagnostics(model.initial_state());
  // Oblate spheroid, semi-axes A < B: area = 2 pi B^2 + pi A^2 / e ln((1 + e)/(1 - e)), e^2 = 1 - A^2/B^2.
  const double A = 1.0 / std::cbrt(4.0), B = 2.0 / std::cbrt(4.0);
  const double e = std::sqrt(1.0 - A * A / (B * B));
  EXPECT_NEAR(d.volume, 4.0 * std::numbers::pi / 3.0, 1e-12);
  EXPECT_NEAR(d.area, 2.0 * std::numbers::pi * B * B + std::numbers::pi * A * A / e * std::log((1.0 + e) / (1.0 - e)), 1e-10);
  EXPECT_NEAR(d.a, A, 1e-12);
  EXPECT_NEAR(d.b, B, 1e-12);
}

// The dimple column: 0 for a spheroid (thickest on the axis); for the biconcave disk (5.5) the
// largest half-thickness of the profile less its half-thickness on the axis, here from the
// reference shape sampled densely (the solver's a comes from its spline, refined between nodes).
TEST(AxisymGeometry, DimpleIsZeroForASpheroidAndTheProfileDepthForTheBiconcaveDisk) {
  Params p;
  p.shape.kind = ShapeKind::spheroid;
  p.shape.axes = {1.0, 2.0, 2.0};
  p.discretization.elements = 48;
  const auto dimple = [](const CapsuleModel& m) {
    const std::vector<std::string> c = m.timeseries_columns();
    return m.timeseries_row(0.0, m.initial_state())[std::find(c.begin(), c.end(), "dimple") - c.begin()];
  };
  EXPECT_NEAR(dimple(CapsuleModel(p)), 0.0, 1e-12);
  p.shape.kind = ShapeKind::biconcave;
  const ReferenceShape disk(p.shape);
  // theta in [0, pi/2]: the half x < 0 of the meridian, from the pole on the axis to the rim.
  double thickest = 0.0;
  for (int k = 0; k <= 100000; ++k) thickest = std::max(thickest, -disk.meridian(0.5 * std::numbers::pi * k / 100000)(0));
  const double depth = thickest + disk.meridian(0.0)(0);
  EXPECT_GT(depth, 0.1);  // the disk is dimpled
  EXPECT_NEAR(dimple(CapsuleModel(p)), depth, 1e-6);
}

}  // namespace
}  // namespace bendcap::axisym
