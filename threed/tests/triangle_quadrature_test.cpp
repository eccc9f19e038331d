#include "threed/triangle_quadrature.hpp"

#include <gtest/gtest.h>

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

TEST(TriangleRule, RejectsNegativeOrder) { EXPECT_THROW(triangle_rule(-1), std::invalid_argument); }

}  // namespace
}  // namespace bendcap::threed
