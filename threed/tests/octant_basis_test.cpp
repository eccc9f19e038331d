// The reflection-reduced basis of threed/octant_basis.hpp: the parity classes against the
// harmonics at reflected points, and its products and least-squares fit against the dense basis at
// every node of the subdivided octahedron.

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <stdexcept>

#include "threed/mesh.hpp"
#include "threed/octant_basis.hpp"

namespace bendcap::threed {
namespace {

// The reduced products sum the same terms as the dense ones in another order: agreement to a few
// hundred roundings of the largest term (|Y_k| <= sqrt((2L + 1)/4 pi) ~ 2 at L = 21, |X| ~ 1).
constexpr double kRoundingTolerance = 1e-12;

TEST(OctantBasis, EachHarmonicIsEvenOrOddUnderEachCoordinateReflectionAsItsClassSays) {
  const int L = 9;
  const SphericalHarmonics sh(L);
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  Eigen::Matrix3Xd points(3, 5);
  for (int j = 0; j < points.cols(); ++j)
    points.col(j) = Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
  const Eigen::MatrixXd Y = sh.basis_at(points);
  for (int sigma = 1; sigma < 8; ++sigma) {
    Eigen::Matrix3Xd reflected = points;
    for (int a = 0; a < 3; ++a)
      if (sigma & (1 << a)) reflected.row(a) *= -1.0;
    const Eigen::MatrixXd Y_reflected = sh.basis_at(reflected);
    for (int l = 0; l <= L; ++l)
      for (int m = -l; m <= l; ++m) {
        const int k = SphericalHarmonics::index(l, m);
        const bool odd = std::popcount(static_cast<unsigned>(OctantBasis::parity_class(l, m) & sigma)) % 2 == 1;
        EXPECT_LT((Y_reflected.col(k) - (odd ? -1.0 : 1.0) * Y.col(k)).cwiseAbs().maxCoeff(), 1e-13)
            << "l = " << l << ", m = " << m << ", reflection " << sigma;
      }
  }
}

TEST(OctantBasis, ProductsAndFitEqualThoseOfTheDenseBasisAtEveryNode) {
  for (int level : {2, 3}) {
    const Eigen::Matrix3Xd labels = unit_sphere_mesh(level).nodes;
    const int L = level == 2 ? 10 : 21;
    const SphericalHarmonics sh(L);
    const OctantBasis basis(sh, labels);
    const Eigen::MatrixXd B = sh.basis_at(labels);
    const Eigen::MatrixXd X = Eigen::MatrixXd::Random(labels.cols(), 3);
    const Eigen::MatrixXd C = Eigen::MatrixXd::Random(sh.size(), 4);
    EXPECT_LT((basis.times(C) - B * C).cwiseAbs().maxCoeff(), kRoundingTolerance) << level;
    const Eigen::MatrixXd dense_fit = (B.transpose() * B).llt().solve(B.transpose() * X);
    EXPECT_LT((basis.fit(X) - dense_fit).cwiseAbs().maxCoeff(), kRoundingTolerance * dense_fit.cwiseAbs().maxCoeff())
        << level;
    // A series of degree L is fitted exactly: the fit is a projection.
    EXPECT_LT((basis.fit(B * C) - C).cwiseAbs().maxCoeff(), kRoundingTolerance) << level;
  }
}

TEST(OctantBasis, StoresAboutOneNodeInEight) {
  const Eigen::Matrix3Xd labels = unit_sphere_mesh(4).nodes;
  const OctantBasis basis(SphericalHarmonics(10), labels);
  // One orbit per node of the closed octant, a face of 32 node intervals a side: 33 * 34 / 2 = 561
  // of the 4098 nodes.
  EXPECT_EQ(basis.node_count(), labels.cols());
  EXPECT_EQ(basis.orbit_count(), 561);
}

TEST(OctantBasis, RefusesLabelsThatTheReflectionsDoNotMapOntoThemselves) {
  const Eigen::Matrix3Xd labels = unit_sphere_mesh(2).nodes;
  const SphericalHarmonics sh(4);
  Eigen::Matrix3Xd moved = labels;
  moved.col(7) = Eigen::Vector3d(moved(0, 7) + 1e-3, moved(1, 7), moved(2, 7)).normalized();
  EXPECT_THROW(OctantBasis(sh, moved), std::invalid_argument);
  Eigen::Matrix3Xd doubled = labels;
  doubled.col(7) = doubled.col(8);
  EXPECT_THROW(OctantBasis(sh, doubled), std::invalid_argument);
  EXPECT_THROW(OctantBasis(SphericalHarmonics(20), labels), std::invalid_argument);  // 441 coefficients, 258 nodes
}

}  // namespace
}  // namespace bendcap::threed
