#include "common/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bendcap {
namespace {

// Exactness to rounding: the rules are built in double precision from well-conditioned moments.
constexpr double kExactTol = 1e-13;

double integrate(const QuadratureRule& rule, int power) {
  double sum = 0.0;
  for (int i = 0; i < rule.size(); ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], power);
  return sum;
}

TEST(GaussLegendre, IsExactForDegreeTwoNMinusOne) {
  for (int n : {1, 2, 4, 8, 16}) {
    const QuadratureRule rule = gauss_legendre_unit(n);
    for (int p = 0; p <= 2 * n - 1; ++p) EXPECT_NEAR(integrate(rule, p), 1.0 / (p + 1), kExactTol) << "n=" << n << " p=" << p;
  }
}

TEST(GaussLog, IsExactForDegreeTwoNMinusOneAgainstMinusLog) {
  // int_0^1 -ln(t) t^p dt = 1 / (p + 1)^2.
  for (int n : {1, 2, 3, 6, 10, 16}) {
    const QuadratureRule rule = gauss_log_unit(n);
    for (int p = 0; p <= 2 * n - 1; ++p)
      EXPECT_NEAR(integrate(rule, p), 1.0 / ((p + 1.0) * (p + 1.0)), kExactTol) << "n=" << n << " p=" << p;
  }
}

TEST(GaussLog, NodesLieInsideTheIntervalWithPositiveWeights) {
  const QuadratureRule rule = gauss_log_unit(12);
  for (int i = 0; i < rule.size(); ++i) {
    EXPECT_GT(rule.nodes[i], 0.0);
    EXPECT_LT(rule.nodes[i], 1.0);
    EXPECT_GT(rule.weights[i], 0.0);
  }
}

TEST(GaussLog, IntegratesASmoothFunctionSpectrally) {
  // int_0^1 -ln(t) cos(t) dt = Si(1) = 0.946083070367183...
  const QuadratureRule rule = gauss_log_unit(8);
  double sum = 0.0;
  for (int i = 0; i < rule.size(); ++i) sum += rule.weights[i] * std::cos(rule.nodes[i]);
  EXPECT_NEAR(sum, 0.9460830703671830, 1e-14);
}

}  // namespace
}  // namespace bendcap
