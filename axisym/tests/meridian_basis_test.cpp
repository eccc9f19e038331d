#include "axisym/meridian_basis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace bendcap::axisym {
namespace {

// Smooth test functions of the right parity about both poles, with their derivatives.
double even_f(double t) { return std::exp(std::cos(t)); }
double even_df(double t) { return -std::sin(t) * std::exp(std::cos(t)); }
double odd_f(double t) { return std::sin(t) * std::exp(std::cos(t)); }
double odd_df(double t) { return (std::cos(t) - std::sin(t) * std::sin(t)) * std::exp(std::cos(t)); }

Eigen::VectorXd sample(const MeridianBasis& basis, double (*f)(double)) {
  Eigen::VectorXd v(basis.nodes());
  for (int j = 0; j < basis.nodes(); ++j) v(j) = f(basis.theta(j));
  return v;
}

double max_error(const MeridianBasis& basis, const Eigen::VectorXd& values, double (*exact)(double)) {
  double err = 0.0;
  for (int j = 0; j < basis.nodes(); ++j) err = std::max(err, std::abs(values(j) - exact(basis.theta(j))));
  return err;
}

// exp(cos t) has Fourier coefficients I_k(1) ~ 1/(2^k k!): at N = 32 the truncation error is far
// below rounding, so derivatives are exact to ~1e-12 (rounding amplified by N).
TEST(MeridianBasis, DifferentiatesEvenAndOddFunctionsSpectrally) {
  const MeridianBasis basis(32, 0.0);
  EXPECT_LT(max_error(basis, basis.node_derivative(Parity::even, 1) * sample(basis, even_f), even_df), 1e-12);
  EXPECT_LT(max_error(basis, basis.node_derivative(Parity::odd, 1) * sample(basis, odd_f), odd_df), 1e-12);
}

TEST(MeridianBasis, ErrorFallsExponentiallyWithMarkers) {
  double previous = 1.0;
  for (int n : {4, 6, 8, 10}) {
    const MeridianBasis basis(n, 0.0);
    const double err = max_error(basis, basis.node_derivative(Parity::even, 1) * sample(basis, even_f), even_df);
    EXPECT_LT(err, 0.1 * previous) << "N = " << n;  // each +2 markers gains more than a decade
    previous = err;
  }
}

TEST(MeridianBasis, InterpolatesBetweenMarkers) {
  const MeridianBasis basis(24, 0.0);
  const std::vector<double> thetas = {0.013, 0.5, 1.7, 3.1};
  const Eigen::VectorXd even = basis.evaluation(Parity::even, thetas, 0) * sample(basis, even_f);
  const Eigen::VectorXd odd = basis.evaluation(Parity::odd, thetas, 0) * sample(basis, odd_f);
  for (size_t i = 0; i < thetas.size(); ++i) {
    EXPECT_NEAR(even(i), even_f(thetas[i]), 1e-13);
    EXPECT_NEAR(odd(i), odd_f(thetas[i]), 1e-13);
  }
  const Eigen::VectorXd c = basis.coefficients(Parity::even, sample(basis, even_f));
  EXPECT_NEAR(basis.evaluate(Parity::even, c, 0.77), even_f(0.77), 1e-13);
}

TEST(MeridianBasis, FilterLeavesResolvedModesAndDampsTheHighest) {
  const MeridianBasis plain(32, 0.0), filtered(32, 36.0);
  const Eigen::VectorXd f = sample(plain, even_f);
  // Resolved content passes (exp(-36 (k/N)^16) ~ 1 - 1e-8 at k = N/4).
  EXPECT_LT((filtered.node_derivative(Parity::even, 1) * f - plain.node_derivative(Parity::even, 1) * f).cwiseAbs().maxCoeff(), 1e-10);
  // The grid-scale mode cos(N theta) is removed.
  Eigen::VectorXd zigzag(plain.nodes());
  for (int j = 0; j < plain.nodes(); ++j) zigzag(j) = (j % 2 == 0) ? 1.0 : -1.0;
  EXPECT_LT(filtered.coefficients(Parity::even, zigzag).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(plain.coefficients(Parity::even, zigzag)(32), 2.0, 1e-12);
}

}  // namespace
}  // namespace bendcap::axisym
