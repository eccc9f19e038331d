#pragma once
// Restarted GMRES (Saad & Schultz 1986) for the second-kind system of eq. (2.2) when lambda != 1
// and for the stages of the implicit step: modified Gram-Schmidt Arnoldi, Givens rotations, restart
// after `restart` steps, optionally right-preconditioned in the flexible form (Saad 1993, SIAM J.
// Sci. Comput. 14), which allows a preconditioner that is itself an iteration. Works on a dense
// matrix or on any operator given as a function. Non-convergence is reported, not thrown.

#include <Eigen/Core>
#include <functional>
#include <string>

namespace bendcap {

struct GmresOptions {
  int restart = 50;           ///< Krylov dimension before a restart
  int max_iterations = 1000;  ///< cap on the total number of Arnoldi steps (matrix-vector products)
  double tolerance = 1e-10;   ///< stop when |b - A x| <= tolerance |b|
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

struct SolveReport {
  /// Arnoldi steps taken: one operator application each, plus one for the initial residual and
  /// one for the true residual at the end of every cycle that did not converge.
  int iterations;
  /// |b - A x| / |b| at exit: the cycle's least-squares residual when it converged (equal to the
  /// true one to rounding), else recomputed.
  double residual;
  bool converged;   ///< residual <= tolerance
};

/// "" when the solve converged, else "linear solve failed: METHOD did not converge for eq. (2.2)
/// (N iterations, residual R)": an evaluation's trouble (common/model.hpp).
std::string solve_trouble(const SolveReport& report, const std::string& method);

/// y = A x for a vector of the problem's size.
using LinearOperator = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Solves A x = b. @param x on entry the initial guess (resized to zero if its size differs
/// from b's), on exit the solution. @param preconditioner P of the right-preconditioned system
/// A P y = b, x = P y (none when empty); the residual is that of A x = b either way.
SolveReport gmres(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const GmresOptions& options = {}, const LinearOperator& preconditioner = {});

/// The same for a dense square matrix A [n x n].
SolveReport gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                  const GmresOptions& options = {});

}  // namespace bendcap
