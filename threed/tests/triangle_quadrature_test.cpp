#include "threed/triangle_quadrature.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <stdexcept>

namespace bendcap::threed {
namespace {

// Exactness to rounding: every rule is a short sum of positive terms of size <= 1/2.
constexpr double kExactTol = 1e-14;

double factorial(int n) { return std::tgamma(n + 1.0); }

/// int over the unit triangle of xi^p eta^q = p! q! / (p + q + 2)!.
double exact_monomial(int p, int q) { return factorial(p) * factorial(q) / factorial(p + q + 2); }

double integrate_monomial(const TriangleRule& rule, int p, int q) {
  double sum = 0.0;
  for (int k = 0; k < rule.size(); ++k) sum += rule.weights[k] * std::pow(rule.xi[k], p) * std::pow(rule.eta[k], q);
  return sum;
}

TEST(TriangleRule, IntegratesMonomialsExactlyUpToItsOrder) {
  for (int order = 0; order <= 14; ++order) {
    const TriangleRule rule = triangle_rule(order);
    EXPECT_GE(rule.degree, order);
    for (int p = 0; p <= rule.degree; ++p)
      for (int q = 0; p + q <= rule.degree; ++q)
        EXPECT_NEAR(integrate_monomial(rule, p, q), exact_monomial(p, q), kExactTol)
            << "order " << order << ", xi^" << p << " eta^" << q;
  }
}

TEST(TriangleRule, IsNotExactOneDegreeAboveItsDegree) {
  // The stated degree is sharp: some monomial of degree + 1 is missed (guards the table entries).
  constexpr double kMissTol = 1e-6;
  for (int order : {1, 2, 5, 6, 8}) {
    const TriangleRule rule = triangle_rule(order);
    double worst = 0.0;
    for (int p = 0; p <= rule.degree + 1; ++p)
      worst = std::max(worst, std::abs(integrate_monomial(rule, p, rule.degree + 1 - p) -
                                       exact_monomial(p, rule.degree + 1 - p)));
    EXPECT_GT(worst, kMissTol) << "order " << order;
  }
}

TEST(TriangleRule, HasOneThreeAndSevenPointsThenCollapsedGaussSquares) {
  EXPECT_EQ(triangle_rule(1).size(), 1);
  EXPECT_EQ(triangle_rule(2).size(), 3);
  EXPECT_EQ(triangle_rule(3).size(), 7);
  EXPECT_EQ(triangle_rule(5).size(), 7);
  EXPECT_EQ(triangle_rule(6).size(), 16);  // 4 x 4
  EXPECT_EQ(triangle_rule(8).size(), 25);  // 5 x 5
}

TEST(TriangleRule, PointsLieInsideAndWeightsArePositiveAndSumToOneHalf) {
  for (int order = 0; order <= 14; ++order) {
    const TriangleRule rule = triangle_rule(order);
    double sum = 0.0;
    for (int k = 0; k < rule.size(); ++k) {
      EXPECT_GT(rule.xi[k], 0.0);
      EXPECT_GT(rule.eta[k], 0.0);
      EXPECT_LT(rule.xi[k] + rule.eta[k], 1.0);
      EXPECT_GT(rule.weights[k], 0.0);
      sum += rule.weights[k];
    }
    EXPECT_NEAR(sum, 0.5, kExactTol) << "order " << order;
  }
}

TEST(TriangleRule, PaddingAddsZeroWeightsUpToAMultipleOfTheWidth) {
  const TriangleRule radon = triangle_rule(5);
  const TriangleRule padded = padded_rule(radon, 8);
  ASSERT_EQ(padded.size(), 8);
  for (int q = 0; q < radon.size(); ++q) {
    EXPECT_EQ(padded.xi[q], radon.xi[q]);
    EXPECT_EQ(padded.eta[q], radon.eta[q]);
    EXPECT_EQ(padded.weights[q], radon.weights[q]);
  }
  EXPECT_EQ(padded.weights[7], 0.0);
  EXPECT_EQ(padded_rule(radon, 7).size(), 7);
  EXPECT_EQ(padded_rule(triangle_rule(2), 4).size(), 4);
  EXPECT_THROW(padded_rule(radon, 0), std::invalid_argument);
}

TEST(TriangleRule, RejectsNegativeOrder) { EXPECT_THROW(triangle_rule(-1), std::invalid_argument); }

// The polar rule is not polynomial-exact: on these integrands (smooth after the polar Jacobian) it
// converges spectrally; with the skew metric below (aspect 3) the worst error is 2e-9 with 12
// points per direction and 2e-12 with 16.
constexpr double kPolarTol = 1e-11;
constexpr int kPolarPoints = 16;

const std::array<Eigen::Vector2d, 6> kNodes = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0),
                                               Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.5, 0.0),
                                               Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.0, 0.5)};

/// Exact int over the triangle (0, a, b) of 1 / |y| dy (apex at the origin): h (asinh(s_b / h) -
/// asinh(s_a / h)), h the distance from the apex to the line ab, s the signed position along it.
double inverse_distance_integral(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d t = (b - a).normalized();
  const double h = std::abs(a(0) * t(1) - a(1) * t(0));
  return h * (std::asinh(b.dot(t) / h) - std::asinh(a.dot(t) / h));
}

TEST(PolarTriangleRule, WeightsSumToOneHalfForAnyCentreAndMetric) {
  Eigen::Matrix2d sheared;
  sheared << 1.0, 0.7, 0.0, 3.0;
  for (const Eigen::Matrix2d& L : {Eigen::Matrix2d(Eigen::Matrix2d::Identity()), sheared})
    for (const Eigen::Vector2d& centre : kNodes) {
      const TriangleRule rule = polar_triangle_rule(centre, L, kPolarPoints);
      double sum = 0.0;
      for (double w : rule.weights) sum += w;
      EXPECT_NEAR(sum, 0.5, kPolarTol);
    }
}

TEST(PolarTriangleRule, IntegratesTheInverseDistanceFromEveryNodeInASkewMetric) {
  // int 1 / |L (xi - c)| dxi = (1 / det L) int over L (T - c) of 1 / |y| dy, summed over the
  // sub-triangles (c, A, B) of the edges AB not through c.
  Eigen::Matrix2d L;
  L << 1.0, 0.7, 0.0, 3.0;
  const std::array<Eigen::Vector2d, 3> vertices = {kNodes[0], kNodes[1], kNodes[2]};
  for (const Eigen::Vector2d& centre : kNodes) {
    double exact = 0.0;
    for (int edge = 0; edge < 3; ++edge) {
      const Eigen::Vector2d a = L * (vertices[edge] - centre), b = L * (vertices[(edge + 1) % 3] - centre);
      if (std::abs(a(0) * b(1) - a(1) * b(0)) > 1e-12) exact += inverse_distance_integral(a, b) / L.determinant();
    }
    const TriangleRule rule = polar_triangle_rule(centre, L, kPolarPoints);
    double sum = 0.0;
    for (int q = 0; q < rule.size(); ++q) sum += rule.weights[q] / (L * (Eigen::Vector2d(rule.xi[q], rule.eta[q]) - centre)).norm();
    EXPECT_NEAR(sum, exact, kPolarTol * exact) << "centre " << centre.transpose();
  }
}

TEST(PolarTriangleRule, PlacesEveryPointInsideTheTriangle) {
  const TriangleRule rule = polar_triangle_rule(kNodes[3], Eigen::Matrix2d::Identity(), 8);
  for (int q = 0; q < rule.size(); ++q) {
    EXPECT_GE(rule.xi[q], 0.0);
    EXPECT_GE(rule.eta[q], 0.0);
    EXPECT_LE(rule.xi[q] + rule.eta[q], 1.0 + 1e-15);
    EXPECT_GT(rule.weights[q], 0.0);
  }
}

}  // namespace
}  // namespace bendcap::threed
