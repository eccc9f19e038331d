#pragma once
// Restarted GMRES (Saad & Schultz 1986) for the second-kind system of eq. (2.2) when lambda != 1:
// modified Gram-Schmidt Arnoldi, Givens rotations, restart after `restart` steps. Works on a dense
// matrix or on any operator given as a function. Non-convergence is reported, not thrown.

#include <Eigen/Core>
#include <functional>

namespace bendcap::threed {

struct GmresOptions {
  int restart = 50;           ///< Krylov dimension before a restart
  int max_iterations = 1000;  ///< cap on the total number of Arnoldi steps (matrix-vector products)
  double tolerance = 1e-10;   ///< stop when |b - A x| <= tolerance |b|
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

struct SolveReport {
  int iterations;   ///< Arnoldi steps taken (one operator application each, plus one per cycle for the true residual)
  double residual;  ///< |b - A x| / |b| at exit (true residual, recomputed)
  bool converged;   ///< residual <= tolerance
};

/// y = A x for a vector of the problem's size.
using LinearOperator = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Solves A x = b. @param x on entry the initial guess (resized to zero if its size differs
/// from b's), on exit the solution.
SolveReport gmres(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const GmresOptions& options = {});

/// The same for a dense square matrix A [n x n].
SolveReport gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const GmresOptions& options = {});

}  // namespace bendcap::threed
