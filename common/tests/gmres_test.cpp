#include "common/gmres.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

namespace bendcap {
namespace {

// The solver's own stopping test: relative residual 1e-10 (the default), checked on the error too.
constexpr double kSolveTol = 1e-10;
// Error bound |x - x_exact| <= cond(A) * residual; the test matrices have cond(A) < 10.
constexpr double kErrorTol = 1e-9;

/// I + 0.5 R / sqrt(n) with R uniform in [-1, 1]: singular values within about [0.4, 1.6].
Eigen::MatrixXd well_conditioned_matrix(int n) {
  std::srand(7);
  return Eigen::MatrixXd::Identity(n, n) + 0.5 / std::sqrt(n) * Eigen::MatrixXd::Random(n, n);
}

// Converged within its first cycle, the solve applies the operator once per iteration and once for
// the initial residual: no application to recompute the final residual.
TEST(Gmres, AppliesTheOperatorOncePerIterationAndOnceForTheInitialResidual) {
  constexpr int kSize = 100;
  const Eigen::MatrixXd A = well_conditioned_matrix(kSize);
  const Eigen::VectorXd b = A * Eigen::VectorXd::Random(kSize);
  int applications = 0;
  Eigen::VectorXd x;
  const SolveReport report = gmres(
      [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
        ++applications;
        return A * v;
      },
      b, x);
  ASSERT_TRUE(report.converged);
  ASSERT_LT(report.iterations, GmresOptions{}.restart);  // one cycle
  EXPECT_EQ(applications, report.iterations + 1);
  EXPECT_LE((b - A * x).norm() / b.norm(), kSolveTol * (1 + 1e-3));
}

TEST(Gmres, SolvesARandomWellConditionedSystem) {
  constexpr int kSize = 200;
  const Eigen::MatrixXd A = well_conditioned_matrix(kSize);
  const Eigen::VectorXd x_exact = Eigen::VectorXd::Random(kSize);
  const Eigen::VectorXd b = A * x_exact;
  Eigen::VectorXd x;
  const SolveReport report = gmres(A, b, x);
  RecordProperty("iterations", report.iterations);
  EXPECT_TRUE(report.converged);
  EXPECT_LE(report.residual, kSolveTol);
  EXPECT_NEAR((b - A * x).norm() / b.norm(), report.residual, 1e-14);  // the cycle's estimate is the true residual
  EXPECT_LT((x - x_exact).cwiseAbs().maxCoeff(), kErrorTol);
  EXPECT_GT(report.iterations, 0);
  EXPECT_LT(report.iterations, kSize);  // clustered spectrum: far fewer steps than the size
}

TEST(Gmres, RestartsAndStillConverges) {
  constexpr int kSize = 100;
  const Eigen::MatrixXd A = well_conditioned_matrix(kSize);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(kSize);
  Eigen::VectorXd x;
  GmresOptions options;
  options.restart = 5;
  const SolveReport report = gmres(A, b, x, options);
  EXPECT_TRUE(report.converged);
  EXPECT_GT(report.iterations, options.restart);
  EXPECT_LE((b - A * x).norm() / b.norm(), kSolveTol);
}

/// A = W D: W well conditioned, D diagonal with 10^e for e evenly spaced over [0, decades].
struct ScaledSystem {
  Eigen::MatrixXd W;
  Eigen::VectorXd d;
  Eigen::MatrixXd A;
};
ScaledSystem scaled_system(int n, double decades) {
  ScaledSystem s{well_conditioned_matrix(n),
                 Eigen::VectorXd::LinSpaced(n, 0.0, decades).unaryExpr([](double e) { return std::pow(10.0, e); }), {}};
  s.A = s.W * s.d.asDiagonal();
  return s;
}

// A = W D with W well conditioned and D diagonal over four decades: P = D^{-1} makes A P = W, so the
// preconditioned solve takes W's iterations, and x = P y solves A x = b to the solver's tolerance.
TEST(Gmres, RightPreconditioningSolvesTheOriginalSystemInTheIterationsOfThePreconditionedOne) {
  constexpr int kSize = 150;
  const auto [W, d, A] = scaled_system(kSize, 4.0);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(kSize);
  Eigen::VectorXd x_plain, x_scaled, x;
  const SolveReport plain = gmres(A, b, x_plain);
  const SolveReport scaled = gmres(W, b, x_scaled);
  const SolveReport preconditioned =
      gmres([&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return A * v; }, b, x, {},
            [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return v.cwiseQuotient(d); });
  ASSERT_TRUE(preconditioned.converged);
  EXPECT_EQ(preconditioned.iterations, scaled.iterations);
  EXPECT_GT(plain.iterations, 2 * preconditioned.iterations);
  EXPECT_LE((b - A * x).norm() / b.norm(), kSolveTol * (1 + 1e-3));
}

// A preconditioner that differs from one application to the next (as an inner iteration does) is
// what the flexible form allows: the solve still converges to the true residual.
TEST(Gmres, AFlexiblePreconditionerThatChangesFromCallToCallStillConverges) {
  constexpr int kSize = 150;
  const auto [W, d, A] = scaled_system(kSize, 3.0);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(kSize);
  int calls = 0;
  Eigen::VectorXd x;
  const SolveReport report =
      gmres([&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return A * v; }, b, x, {},
            [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
              const double scale = 1.0 + 0.5 * std::sin(++calls);  // between 0.5 and 1.5 of D^{-1}
              return scale * v.cwiseQuotient(d);
            });
  ASSERT_TRUE(report.converged);
  EXPECT_LE((b - A * x).norm() / b.norm(), kSolveTol * (1 + 1e-3));
}

TEST(Gmres, ReportsNonConvergenceWhenTheIterationCapIsHit) {
  constexpr int kSize = 100;
  const Eigen::MatrixXd A = well_conditioned_matrix(kSize);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(kSize);
  Eigen::VectorXd x;
  GmresOptions options;
  options.max_iterations = 3;
  SolveReport report{};
  EXPECT_NO_THROW(report = gmres(A, b, x, options));
  EXPECT_FALSE(report.converged);
  EXPECT_EQ(report.iterations, 3);
  EXPECT_GT(report.residual, options.tolerance);
  EXPECT_LT(report.residual, 1.0);  // three steps still reduce the residual
}

TEST(Gmres, AcceptsAMatrixFreeOperatorAndAnInitialGuess) {
  // A diagonal operator given as a function; starting at the solution takes no steps.
  const Eigen::VectorXd diagonal = Eigen::VectorXd::LinSpaced(50, 1.0, 2.0);
  const LinearOperator A = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return diagonal.cwiseProduct(v); };
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(50);
  Eigen::VectorXd x = b.cwiseQuotient(diagonal);
  const SolveReport report = gmres(A, b, x);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.iterations, 0);
  x.resize(0);
  EXPECT_TRUE(gmres(A, b, x).converged);
  EXPECT_LT((x - b.cwiseQuotient(diagonal)).cwiseAbs().maxCoeff(), kErrorTol);
}

// An evaluation's trouble names the method, the iterations and the residual of a failed solve only.
TEST(Gmres, SolveTroubleDescribesAFailedSolveOnly) {
  EXPECT_EQ(solve_trouble({12, 1e-13, true}, "GMRES"), "");
  const std::string failed = solve_trouble({1000, 3e-4, false}, "GMRES");
  EXPECT_NE(failed.find("linear solve failed: GMRES did not converge for eq. (2.2) (1000 iterations"), std::string::npos)
      << failed;
  EXPECT_NE(failed.find("residual 0.0003"), std::string::npos) << failed;
}

TEST(Gmres, RejectsBadOptions) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  Eigen::VectorXd x;
  GmresOptions options;
  options.restart = 0;
  EXPECT_THROW(gmres(A, Eigen::VectorXd::Ones(3), x, options), std::invalid_argument);
  EXPECT_THROW(gmres(A, Eigen::VectorXd::Ones(4), x), std::invalid_argument);
}

}  // namespace
}  // namespace bendcap
