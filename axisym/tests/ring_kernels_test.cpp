#include "axisym/ring_kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gsl/gsl_mode.h>
#include <gsl/gsl_sf_ellint.h>

#include "common/stokes_green.hpp"

namespace bendcap::axisym {
namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// The acceptance tolerance of the ring kernels against direct azimuthal quadrature; the
// trapezoidal rule on the periodic integrand is spectrally accurate for separated points, so the
// reference is exact to rounding and 1e-10 measures the elliptic-integral path.
constexpr double kRingTol = 1e-10;

// Direct azimuthal quadrature of the 3D kernels (trapezoid, n points), projected on the
// meridional plane phi0 = 0: rows (x, y) = target components, columns = (x, radial) source.
struct DirectRing {
  Matrix2d M = Matrix2d::Zero();
  Matrix2d D = Matrix2d::Zero();
};
DirectRing direct_ring(const Vector2d& x0, const Vector2d& x, const Vector2d& n, int points) {
  DirectRing out;
  const Vector3d target(x0(0), x0(1), 0.0);
  const double h = 2.0 * std::numbers::pi / points;
  for (int i = 0; i < points; ++i) {
    const double phi = h * i;
    const Vector3d e_r(0.0, std::cos(phi), std::sin(phi));
    const Vector3d source(x(0), x(1) * e_r(1), x(1) * e_r(2));
    const Vector3d normal(n(0), n(1) * e_r(1), n(1) * e_r(2));
    const Vector3d d = source - target;
    const Eigen::Matrix3d G = stokeslet(d);
    const Eigen::Matrix3d K = stresslet_dot_normal(d, normal);
    for (int a = 0; a < 2; ++a) {
      out.M(a, 0) += h * x(1) * G(a, 0);
      out.M(a, 1) += h * x(1) * G.row(a).dot(e_r);
      out.D(a, 0) += h * x(1) * K(a, 0);
      out.D(a, 1) += h * x(1) * K.row(a).dot(e_r);
    }
  }
  return out;
}

struct Pair {
  Vector2d x0, x, n;
};

class RingKernelAgainstQuadrature : public ::testing::TestWithParam<Pair> {};

TEST_P(RingKernelAgainstQuadrature, EqualsDirectAzimuthalIntegral) {
  const Pair& p = GetParam();
  const DirectRing direct = direct_ring(p.x0, p.x, p.n.normalized(), 4000);
  const Matrix2d M = ring_single_layer(p.x0, p.x);
  const Matrix2d D = ring_double_layer(p.x0, p.x, p.n.normalized());
  const double m_scale = direct.M.cwiseAbs().maxCoeff();
  const double d_scale = direct.D.cwiseAbs().maxCoeff();
  EXPECT_LT((M - direct.M).cwiseAbs().maxCoeff(), kRingTol * m_scale) << "M =\n" << M << "\ndirect =\n" << direct.M;
  EXPECT_LT((D - direct.D).cwiseAbs().maxCoeff(), kRingTol * d_scale) << "D =\n" << D << "\ndirect =\n" << direct.D;
}

// Pairs span both branches of the moments (k^2 below and above the series threshold 0.1),
// targets near and on the axis, and sources near the axis.
INSTANTIATE_TEST_SUITE_P(
    SeparatedPoints, RingKernelAgainstQuadrature,
    ::testing::Values(Pair{{0.0, 1.0}, {0.5, 0.8}, {0.3, 1.0}},     // k^2 ~ 0.94
                      Pair{{0.0, 1.0}, {2.0, 1.5}, {1.0, 0.2}},     // k^2 ~ 0.55
                      Pair{{0.1, 0.3}, {1.2, 1.0}, {-0.5, 1.0}},    // k^2 ~ 0.4
                      Pair{{0.0, 0.05}, {0.7, 0.9}, {0.6, 0.8}},    // k^2 ~ 0.25
                      Pair{{-0.4, 1e-3}, {0.3, 0.7}, {0.2, 1.0}},   // target near the axis
                      Pair{{0.9, 0.0}, {0.2, 0.6}, {1.0, 0.4}},     // target on the axis, k = 0
                      Pair{{0.0, 1.2}, {0.8, 1e-3}, {1.0, 0.0}},    // source near the axis
                      Pair{{0.0, 0.5}, {0.0, 2.5}, {0.0, 1.0}}));   // same axial station

// Near the ring, M_xx and M_ss - kRingLogCoefficient * ln(r) tend to finite limits along any
// fixed direction of approach; the off-diagonal terms stay bounded.
TEST(RingSingleLayer, DiagonalHasTheStatedLogSingularity) {
  const Vector2d x0(0.2, 0.9);
  const Vector2d direction = Vector2d(0.6, 0.8);
  auto remainder = [&](double r) {
    const Matrix2d M = ring_single_layer(x0, x0 + r * direction);
    Matrix2d R = M;
    R(0, 0) -= kRingLogCoefficient * std::log(r);
    R(1, 1) -= kRingLogCoefficient * std::log(r);
    return R;
  };
  const Matrix2d r4 = remainder(1e-4), r6 = remainder(1e-6), r8 = remainder(1e-8);
  // The remainder converges like r ln r: changes of O(1e-4) then O(1e-6) between the three radii.
  EXPECT_LT((r6 - r8).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((r6 - r8).cwiseAbs().maxCoeff(), 0.05 * (r4 - r6).cwiseAbs().maxCoeff() + 1e-9);
  // Without the subtraction the diagonal grows with slope kRingLogCoefficient in ln r.
  const Matrix2d near = ring_single_layer(x0, x0 + 1e-8 * direction);
  const Matrix2d far = ring_single_layer(x0, x0 + 1e-6 * direction);
  const double slope_log = std::log(1e-8) - std::log(1e-6);
  EXPECT_NEAR((near(0, 0) - far(0, 0)) / slope_log, kRingLogCoefficient, 1e-5);
  EXPECT_NEAR((near(1, 1) - far(1, 1)) / slope_log, kRingLogCoefficient, 1e-5);
}

}  // namespace
}  // namespace bendcap::axisym

namespace bendcap::axisym {
namespace {

// The AGM evaluation of K and E, and the gsl one, against GSL's Carlson forms over the whole range
// of k used by the kernels, including k' -> 0 next to the ring. 1e-14 relative: both are exact to a
// few ulps (E = K - k^2 R_D / 3 loses a few more to cancellation as k' -> 0).
TEST(CompleteEllipticIntegrals, AgreeWithGslCarlsonForms) {
  for (double kp2 : {1e-14, 1e-10, 1e-6, 1e-3, 0.05, 0.3, 0.5, 0.8, 0.9, 0.99}) {
    const double k2 = 1.0 - kp2;
    const CompleteEllipticIntegrals ke = complete_elliptic_integrals(k2, kp2);
    const double K = gsl_sf_ellint_RF(0.0, kp2, 1.0, GSL_PREC_DOUBLE);
    const double E = K - k2 / 3.0 * gsl_sf_ellint_RD(0.0, kp2, 1.0, GSL_PREC_DOUBLE);
    EXPECT_NEAR(ke.K / K, 1.0, 1e-14) << "k'^2 = " << kp2;
    EXPECT_NEAR(ke.E / E, 1.0, 1e-14) << "k'^2 = " << kp2;
    const CompleteEllipticIntegrals by_gsl = complete_elliptic_integrals(k2, kp2, EllipticIntegrals::gsl);
    EXPECT_NEAR(by_gsl.K / K, 1.0, 1e-14) << "k'^2 = " << kp2;
    EXPECT_NEAR(by_gsl.E / E, 1.0, 1e-14) << "k'^2 = " << kp2;
  }
  // GSL's own complete integrals take the modulus k (not m = k^2).
  const CompleteEllipticIntegrals half = complete_elliptic_integrals(0.25, 0.75);
  EXPECT_NEAR(half.K, gsl_sf_ellint_Kcomp(0.5, GSL_PREC_DOUBLE), 1e-14);
  EXPECT_NEAR(half.E, gsl_sf_ellint_Ecomp(0.5, GSL_PREC_DOUBLE), 1e-14);
}

// The kernels with either evaluation of K and E (discretization.elliptic_integrals), far from the
// source, next to it (k -> 1) and with the target on the axis (k = 0: the series path, where the
// two must agree exactly).
TEST(RingKernels, AgmAndGslEllipticIntegralsGiveTheSameKernels) {
  const Vector2d source(0.3, 1.1), normal(0.6, 0.8);
  for (const Vector2d& x0 : {Vector2d(-1.0, 0.4), Vector2d(0.3 + 1e-5, 1.1 - 2e-5), Vector2d(0.9, 0.0)}) {
    const Matrix2d M = ring_single_layer(x0, source), M_gsl = ring_single_layer(x0, source, EllipticIntegrals::gsl);
    const Matrix2d D = ring_double_layer(x0, source, normal),
                   D_gsl = ring_double_layer(x0, source, normal, EllipticIntegrals::gsl);
    EXPECT_LT((M - M_gsl).cwiseAbs().maxCoeff(), 1e-13 * M.cwiseAbs().maxCoeff()) << x0.transpose();
    EXPECT_LT((D - D_gsl).cwiseAbs().maxCoeff(), 1e-13 * D.cwiseAbs().maxCoeff()) << x0.transpose();
  }
}

}  // namespace
}  // namespace bendcap::axisym

namespace bendcap::axisym {
namespace {

// The batch sums (vectorized over the points, both branches of the moments computed and one
// selected) against the one-point kernels, for sources spread over the meridional half-plane and
// near the target, and for targets off and on the axis. Same formulas, summed in another order:
// equal to rounding (1e-13 of the largest term).
TEST(RingKernelBatches, EqualThePointKernels) {
  constexpr int kPoints = 37;  // not a multiple of the vector width: the remainder loop too
  std::vector<double> x(kPoints), sigma(kPoints), n_x(kPoints), n_sigma(kPoints), g_x(kPoints), g_sigma(kPoints);
  for (int q = 0; q < kPoints; ++q) {
    const double t = (q + 0.5) / kPoints;
    x[q] = 1.5 * std::cos(std::numbers::pi * t), sigma[q] = 1.2 * std::sin(std::numbers::pi * t) + 1e-3 * q;
    n_x[q] = std::cos(std::numbers::pi * t), n_sigma[q] = std::sin(std::numbers::pi * t);
    g_x[q] = std::sin(3.0 * q), g_sigma[q] = std::cos(2.0 * q);
  }
  const RingSourceView view{x.data(), sigma.data(), n_x.data(), n_sigma.data()};
  for (const Vector2d& x0 : {Vector2d(0.2, 0.9), Vector2d(1.4, 0.05), Vector2d(-0.3, 0.0),
                            Vector2d(x[5] + 1e-4, sigma[5] - 2e-4)}) {  // next to a source: k -> 1
    Vector2d expected = Vector2d::Zero();
    double scale = 0.0;
    std::vector<double> xx(kPoints), xs(kPoints), sx(kPoints), ss(kPoints);
    ring_double_layer_row(x0, view, g_x.data(), 0, kPoints, {xx.data(), xs.data(), sx.data(), ss.data()});
    for (int q = 0; q < kPoints; ++q) {
      const Vector2d source(x[q], sigma[q]);
      const Vector2d term = ring_single_layer(x0, source) * Vector2d(g_x[q], g_sigma[q]);
      expected += term;
      scale = std::max(scale, term.cwiseAbs().maxCoeff());
      const Matrix2d D = g_x[q] * ring_double_layer(x0, source, Vector2d(n_x[q], n_sigma[q]));
      const double d_scale = D.cwiseAbs().maxCoeff();
      EXPECT_NEAR(xx[q], D(0, 0), 1e-13 * d_scale) << "x0 = " << x0.transpose() << ", q = " << q;
      EXPECT_NEAR(xs[q], D(0, 1), 1e-13 * d_scale);
      EXPECT_NEAR(sx[q], D(1, 0), 1e-13 * d_scale);
      EXPECT_NEAR(ss[q], D(1, 1), 1e-13 * d_scale);
    }
    const Vector2d sum = ring_single_layer_sum(x0, view, g_x.data(), g_sigma.data(), 0, kPoints);
    EXPECT_LT((sum - expected).cwiseAbs().maxCoeff(), 1e-13 * kPoints * scale) << "x0 = " << x0.transpose();
    // A range that starts inside the arrays (one element's points): the sum over it plus the sum
    // over the points before it is the whole sum, and the row is written from out[0] on (the same
    // values, up to how the compiler splits the loop into vectors).
    constexpr int kBegin = 11;
    const Vector2d head = ring_single_layer_sum(x0, view, g_x.data(), g_sigma.data(), 0, kBegin);
    const Vector2d tail = ring_single_layer_sum(x0, view, g_x.data(), g_sigma.data(), kBegin, kPoints);
    EXPECT_LT((head + tail - expected).cwiseAbs().maxCoeff(), 1e-13 * kPoints * scale);
    std::vector<double> part_xx(kPoints - kBegin), part_xs(kPoints - kBegin), part_sx(kPoints - kBegin),
        part_ss(kPoints - kBegin);
    ring_double_layer_row(x0, view, g_x.data(), kBegin, kPoints,
                          {part_xx.data(), part_xs.data(), part_sx.data(), part_ss.data()});
    for (int q = kBegin; q < kPoints; ++q) {
      EXPECT_NEAR(part_xx[q - kBegin], xx[q], 1e-14 * std::abs(xx[q])) << "q = " << q;
      EXPECT_NEAR(part_xs[q - kBegin], xs[q], 1e-14 * std::abs(xs[q]));
      EXPECT_NEAR(part_sx[q - kBegin], sx[q], 1e-14 * std::abs(sx[q]));
      EXPECT_NEAR(part_ss[q - kBegin], ss[q], 1e-14 * std::abs(ss[q]));
    }
  }
}

}  // namespace
}  // namespace bendcap::axisym
