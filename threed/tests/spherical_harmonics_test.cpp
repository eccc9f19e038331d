// The spherical-harmonic transforms of threed/spherical_harmonics.hpp: orthonormality on the
// grid, agreement with Boost.Math's Y_lm, derivatives against finite differences of the series,
// and analyze() as the adjoint of synthesize().

#include <gtest/gtest.h>

#include <boost/math/special_functions/spherical_harmonic.hpp>
#include <cmath>
#include <stdexcept>

#include "threed/spherical_harmonics.hpp"

namespace bendcap::threed {
namespace {

using Derivative = SphericalHarmonics::Derivative;

TEST(SphericalHarmonics, GridQuadratureMakesTheBasisOrthonormal) {
  const SphericalHarmonics sh(12);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(sh.size(), sh.size());
  // Products of two degree-12 harmonics have degree 24 <= 2L: integrated exactly (to rounding).
  const Eigen::MatrixXd gram = sh.analyze(sh.synthesize(identity, Derivative::value), Derivative::value);
  EXPECT_LT((gram - identity).cwiseAbs().maxCoeff(), 1e-13);
}

// A series of degree 3L/2 on the grid of degree L (what the spectral mechanics takes for the
// series of 2 kappa_m): on the points of SphericalHarmonics(L), and orthonormal there, since its
// 3(L + 1)/2 + 1 Gauss rings integrate exactly the degree-3L products of two such harmonics
// (L = 12: 20 rings, exact to degree 39 >= 36; in phi, 40 points resolve the 36 of the products).
TEST(SphericalHarmonics, ASeriesOfHigherDegreeOnAGivenGridIsOrthonormalThere) {
  const SphericalHarmonics grid(12), finer(18, 12);
  ASSERT_EQ(finer.grid_size(), grid.grid_size());
  EXPECT_EQ((finer.grid_points() - grid.grid_points()).cwiseAbs().maxCoeff(), 0.0);
  for (int q = 0; q < grid.grid_size(); q += grid.ring_points()) EXPECT_EQ(finer.weight(q), grid.weight(q));
  const auto gram_error = [](const SphericalHarmonics& sh) {
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(sh.size(), sh.size());
    return (sh.analyze(sh.synthesize(identity, Derivative::value), Derivative::value) - identity).cwiseAbs().maxCoeff();
  };
  EXPECT_LT(gram_error(finer), 1e-13);
  // The highest degree the grid allows, N_theta - 1 = 19, is still orthonormal; 20 is refused.
  EXPECT_LT(gram_error(SphericalHarmonics(19, 12)), 1e-13);
  EXPECT_THROW(SphericalHarmonics(20, 12), std::invalid_argument);
}

TEST(SphericalHarmonics, NormalizedLegendreMatchesBoostSphericalHarmonics) {
  constexpr int L = 30;
  std::vector<double> P((L + 1) * (L + 2) / 2);
  for (double theta : {0.0, 0.3, 1.2, 2.9, M_PI}) {
    normalized_legendre(L, std::cos(theta), std::sin(theta), P.data());
    for (int l = 0; l <= L; ++l)
      for (int m = 0; m <= l; ++m) {
        // Boost's Y_l^m carries the Condon-Shortley phase (-1)^m.
        const double boost_value = (m % 2 ? -1.0 : 1.0) * boost::math::spherical_harmonic_r<double>(l, m, theta, 0.0);
        EXPECT_NEAR(P[l * (l + 1) / 2 + m], boost_value, 1e-12) << "l " << l << " m " << m << " theta " << theta;
      }
  }
}

TEST(SphericalHarmonics, BasisAtGridPointsEqualsSynthesis) {
  const SphericalHarmonics sh(9);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(sh.size(), 2);
  const Eigen::MatrixXd on_grid = sh.synthesize(a, Derivative::value);
  const Eigen::MatrixXd by_basis = sh.basis_at(sh.grid_points()) * a;
  EXPECT_LT((on_grid - by_basis).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SphericalHarmonics, DerivativesMatchCentralDifferencesOfTheSeries) {
  const SphericalHarmonics sh(10);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(sh.size(), 1);
  const auto at = [&](double theta, double phi) {
    Eigen::Matrix3Xd u(3, 1);
    u << std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta);
    return (sh.basis_at(u) * a)(0, 0);
  };
  const Eigen::MatrixXd f_t = sh.synthesize(a, Derivative::theta), f_p = sh.synthesize(a, Derivative::phi),
                        f_tt = sh.synthesize(a, Derivative::theta_theta), f_tp = sh.synthesize(a, Derivative::theta_phi),
                        f_pp = sh.synthesize(a, Derivative::phi_phi);
  // Central differences with h = 1e-4: truncation ~h^2 |f'''| ~ 1e-6 for degree 10 (|f'''| ~ 10^3 |a|).
  constexpr double h = 1e-4, kTolerance = 2e-5;
  for (int q = 0; q < sh.grid_size(); q += 37) {
    const double t = sh.theta(q), p = sh.phi(q), f = at(t, p);
    EXPECT_NEAR(f_t(q, 0), (at(t + h, p) - at(t - h, p)) / (2 * h), kTolerance);
    EXPECT_NEAR(f_p(q, 0), (at(t, p + h) - at(t, p - h)) / (2 * h), kTolerance);
    EXPECT_NEAR(f_tt(q, 0), (at(t + h, p) - 2 * f + at(t - h, p)) / (h * h), 100 * kTolerance);
    EXPECT_NEAR(f_pp(q, 0), (at(t, p + h) - 2 * f + at(t, p - h)) / (h * h), 100 * kTolerance);
    EXPECT_NEAR(f_tp(q, 0), (at(t + h, p + h) - at(t + h, p - h) - at(t - h, p + h) + at(t - h, p - h)) / (4 * h * h),
                100 * kTolerance);
  }
}

TEST(SphericalHarmonics, AnalyzeIsTheAdjointOfSynthesizeForEveryDerivative) {
  const SphericalHarmonics sh(8);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(sh.size(), 1);
  const Eigen::MatrixXd f = Eigen::MatrixXd::Random(sh.grid_size(), 1);
  for (Derivative d : {Derivative::value, Derivative::theta, Derivative::phi, Derivative::theta_theta,
                       Derivative::theta_phi, Derivative::phi_phi}) {
    double grid_product = 0.0;
    const Eigen::MatrixXd s = sh.synthesize(a, d);
    for (int q = 0; q < sh.grid_size(); ++q) grid_product += sh.weight(q) * s(q, 0) * f(q, 0);
    const double coefficient_product = a.col(0).dot(sh.analyze(f, d).col(0));
    EXPECT_NEAR(grid_product, coefficient_product, 1e-10 * std::abs(grid_product) + 1e-12) << int(d);
  }
}

}  // namespace
}  // namespace bendcap::threed
