#include "threed/successive_substitution.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace bendcap::threed {
namespace {

LinearOperator as_operator(const Eigen::MatrixXd& K) {
  return [K](const Eigen::VectorXd& x) -> Eigen::VectorXd { return K * x; };
}

TEST(SuccessiveSubstitution, SolvesAContractionAndAgreesWithGmres) {
  const int n = 40;
  Eigen::MatrixXd K = Eigen::MatrixXd::Random(n, n);
  K *= 0.5 / K.operatorNorm();  // spectral radius <= 0.5: converges ~ 0.5^k
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  Eigen::VectorXd x, y;
  const SolveReport report = successive_substitution(as_operator(K), b, x);
  EXPECT_TRUE(report.converged);
  EXPECT_LT(report.residual, 1e-9);
  EXPECT_LT(report.iterations, 45);
  gmres(Eigen::MatrixXd(Eigen::MatrixXd::Identity(n, n) - K), b, y);
  EXPECT_LT((x - y).norm(), 1e-8 * y.norm());
}

TEST(SuccessiveSubstitution, ReportsDivergenceWithoutThrowing) {
  const Eigen::MatrixXd K = 1.5 * Eigen::MatrixXd::Identity(3, 3);  // spectral radius 1.5
  Eigen::VectorXd x;
  const SolveReport report = successive_substitution(as_operator(K), Eigen::VectorXd::Ones(3), x, 1e-10, 50);
  EXPECT_FALSE(report.converged);
  EXPECT_EQ(report.iterations, 50);
}

}  // namespace
}  // namespace bendcap::threed
