// Tests of common/surface_harmonics (the real harmonics about x, through Boost.Math), of
// common/shape_modes (the mode amplitudes of a surface quadrature) and of the "modes" reference
// shape of common/reference_shapes.

#include "common/shape_modes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "common/quadrature.hpp"
#include "common/reference_shapes.hpp"
#include "common/surface_harmonics.hpp"

namespace bendcap {
namespace {

constexpr double kPi = std::numbers::pi;

/// A product Gauss (in cos theta) x trapezoidal (in phi) rule on the unit sphere: directions and
/// solid-angle weights, exact for harmonics of degree < min(2 n_theta, n_phi).
struct SphereRule {
  std::vector<Eigen::Vector3d> directions;
  std::vector<double> weights;
};

SphereRule sphere_rule(int n_theta, int n_phi) {
  SphereRule r;
  const QuadratureRule g = gauss_legendre_unit(n_theta);
  for (int i = 0; i < g.size(); ++i) {
    const double c = 2.0 * g.nodes[i] - 1.0, s = std::sqrt(1.0 - c * c);
    for (int k = 0; k < n_phi; ++k) {
      const double phi = 2.0 * kPi * k / n_phi;
      r.directions.emplace_back(c, s * std::cos(phi), s * std::sin(phi));  // polar axis x
      r.weights.push_back(2.0 * g.weights[i] * 2.0 * kPi / n_phi);
    }
  }
  return r;
}

/// The surface r(direction) (any positive function) as a SurfaceQuadrature over `rule`: the
/// position r u, the normal from the gradient of |x| - r(x/|x|) and dS = r^2 / (u . n) dOmega.
template <class Radius>
SurfaceQuadrature star_surface(const SphereRule& rule, Radius radius, const Eigen::Vector3d& offset) {
  const Eigen::Index n = static_cast<Eigen::Index>(rule.weights.size());
  SurfaceQuadrature s{Eigen::Matrix3Xd(3, n), Eigen::Matrix3Xd(3, n), Eigen::VectorXd(n)};
  for (Eigen::Index q = 0; q < n; ++q) {
    const Eigen::Vector3d u = rule.directions[static_cast<size_t>(q)];
    const double r = radius(u);
    // Tangential gradient of r on the unit sphere by central differences along two tangents.
    const Eigen::Vector3d t1 = u.unitOrthogonal(), t2 = u.cross(t1);
    const double h = 1e-6;
    const auto along = [&](const Eigen::Vector3d& t) { return (radius((u + h * t).normalized()) - radius((u - h * t).normalized())) / (2 * h); };
    const Eigen::Vector3d n_unnormalised = u - (along(t1) * t1 + along(t2) * t2) / r;
    const Eigen::Vector3d normal = n_unnormalised.normalized();
    s.points.col(q) = r * u + offset;
    s.normals.col(q) = normal;
    s.weights(q) = rule.weights[static_cast<size_t>(q)] * r * r / u.dot(normal);
  }
  return s;
}

TEST(SurfaceHarmonics, LowDegreesHaveTheirClosedForms) {
  const double theta = 0.7, phi = 1.9, c = std::cos(theta), s = std::sin(theta);
  EXPECT_NEAR(surface_harmonic(0, 0, theta, phi), 1.0, 1e-15);
  EXPECT_NEAR(surface_harmonic(2, 0, theta, phi), 0.5 * (3 * c * c - 1), 1e-15);          // P_2
  EXPECT_NEAR(surface_harmonic(1, 1, theta, phi), s * std::cos(phi), 1e-15);              // no Condon-Shortley sign
  EXPECT_NEAR(surface_harmonic(1, -1, theta, phi), s * std::sin(phi), 1e-15);
  EXPECT_NEAR(surface_harmonic(2, 2, theta, phi), std::sqrt(3.0) / 2 * s * s * std::cos(2 * phi), 1e-15);
  EXPECT_NEAR(surface_harmonic(3, -2, theta, phi), std::sqrt(15.0) / 2 * c * s * s * std::sin(2 * phi), 1e-14);
}

TEST(SurfaceHarmonics, AreOrthogonalWithTheMeanSquareOfTheZonalOnes) {
  const int L = 6;
  const SphereRule rule = sphere_rule(L + 2, 2 * L + 2);
  const int size = (L + 1) * (L + 1);
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(size, size);
  const SurfaceHarmonicSet harmonics(L);
  ASSERT_EQ(harmonics.size(), size);
  Eigen::VectorXd Y(size);
  for (size_t q = 0; q < rule.weights.size(); ++q) {
    harmonics.evaluate(rule.directions[q], Y);
    EXPECT_LE(Y.cwiseAbs().maxCoeff(), 1.0 + 1e-14);  // Schmidt semi-normalised: |Y_lm| <= 1
    gram += rule.weights[q] * Y * Y.transpose();
  }
  for (int l = 0; l <= L; ++l)
    for (int m = -l; m <= l; ++m) {
      const int k = l * l + l + m;
      EXPECT_NEAR(gram(k, k), 4 * kPi / (2 * l + 1), 1e-12) << l << " " << m;
      gram(k, k) = 0.0;
    }
  EXPECT_LT(gram.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SurfaceHarmonics, TheRecurrenceAgreesWithEachHarmonicAlone) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const SurfaceHarmonicSet harmonics(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d d(normal(rng), normal(rng), normal(rng));
    Eigen::VectorXd Y(81);
    harmonics.evaluate(3.0 * d, Y);  // any length
    const double theta = std::acos(d.x() / d.norm()), phi = std::atan2(d.z(), d.y());
    for (int l = 0; l <= 8; ++l)
      for (int m = -l; m <= l; ++m) EXPECT_NEAR(Y(l * l + l + m), surface_harmonic(l, m, theta, phi), 1e-13);
  }
}

TEST(ShapeModes, ASphereAnywhereHasNone) {
  const SphereRule rule = sphere_rule(12, 24);
  const SurfaceQuadrature s = star_surface(rule, [](const Eigen::Vector3d&) { return 2.0; }, {0.3, -1.0, 5.0});
  const std::vector<double> a = degree_amplitudes(s, 6);
  EXPECT_NEAR(a[0], 1.0, 1e-14);
  for (int l = 1; l <= 6; ++l) EXPECT_LT(a[static_cast<size_t>(l)], 1e-12) << l;
}

TEST(ShapeModes, OneModeIsFoundAtItsAmplitudeInAnyOrientationAndPlace) {
  const SphereRule rule = sphere_rule(16, 32);
  const double eps = 1e-3;
  for (const auto& [l, m] : std::vector<std::pair<int, int>>{{2, 0}, {3, 2}, {4, -3}, {6, 6}}) {
    const auto radius = [&](const Eigen::Vector3d& u) {
      return 1.5 * (1.0 + eps * surface_harmonic(l, m, std::acos(u.x()), std::atan2(u.z(), u.y())));
    };
    const std::vector<double> a = degree_amplitudes(star_surface(rule, radius, {1.0, 2.0, -3.0}), 6);
    for (int k = 1; k <= 6; ++k) {
      // The mode's own degree at eps, the others at 1.6e-11 or below (l = 1: the normals and
      // weights come from differences of step 1e-6); the rule integrates every product exactly.
      if (k == l) {
        EXPECT_NEAR(a[static_cast<size_t>(k)] / eps, 1.0, 1e-6) << "l = " << l << ", m = " << m;
      } else {
        EXPECT_LT(a[static_cast<size_t>(k)], 1e-10) << "degree " << k << " of l = " << l << ", m = " << m;
      }
    }
  }
}

TEST(ModesShape, HasTheVolumeOfItsEquivalentSphereAndMatchesItsMeridian) {
  ShapeParams p;
  p.kind = ShapeKind::modes;
  p.axes = ShapeParams{}.axes;
  p.modes = {{2, 0, 0.2}, {3, 0, -0.1}, {4, 0, 0.05}};
  p.equivalent_radius = 0.8;
  const ReferenceShape shape(p);
  ASSERT_TRUE(shape.is_axisymmetric());
  // V = pi int sigma^2 dx along the meridian, Gauss-Legendre in theta (a smooth periodic integrand).
  const QuadratureRule g = gauss_legendre_unit(64);
  double volume = 0.0;
  const double h = 1e-6;
  for (int i = 0; i < g.size(); ++i) {
    const double theta = kPi * g.nodes[i];
    const Eigen::Vector2d x = shape.meridian(theta);
    const double dx = (shape.meridian(theta + h)(0) - shape.meridian(theta - h)(0)) / (2 * h);
    volume += kPi * g.weights[i] * kPi * x(1) * x(1) * dx;
    // The 3D surface at phi = 0 and pi/2 is the meridian swept about x.
    const Eigen::Vector3d y = shape.surface(theta, 0.0), z = shape.surface(theta, kPi / 2);
    EXPECT_NEAR((y - Eigen::Vector3d(x(0), x(1), 0.0)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((z - Eigen::Vector3d(x(0), 0.0, x(1))).norm(), 0.0, 1e-14);
  }
  EXPECT_NEAR(volume, 4.0 / 3.0 * kPi * 0.8 * 0.8 * 0.8, 1e-8);
  // theta = 0 is the pole of smallest x, where the polar angle from +x is pi: r = R (1 + sum eps (-1)^l).
  const double R_ratio = shape.meridian(0.0).norm() / shape.meridian(kPi).norm();
  EXPECT_NEAR(R_ratio, (1.0 + 0.2 + 0.1 + 0.05) / (1.0 + 0.2 - 0.1 + 0.05), 1e-14);
  EXPECT_LT(shape.meridian(0.0)(0), 0.0);
}

TEST(ModesShape, ANonZonalModeIsNotAxisymmetric) {
  ShapeParams p;
  p.kind = ShapeKind::modes;
  p.modes = {{2, 1, 0.1}};
  EXPECT_FALSE(ReferenceShape(p).is_axisymmetric());
}

}  // namespace
}  // namespace bendcap
