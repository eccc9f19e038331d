#include "common/gmres.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/interrupt.hpp"

namespace bendcap {

void GmresOptions::validate() const {
  if (restart < 1) throw std::invalid_argument("gmres.restart must be >= 1 (got " + std::to_string(restart) + ")");
  if (max_iterations < 0)
    throw std::invalid_argument("gmres.max_iterations must be >= 0 (got " + std::to_string(max_iterations) + ")");
  if (!(tolerance > 0.0))
    throw std::invalid_argument("gmres.tolerance must be > 0 (got " + std::to_string(tolerance) + ")");
}

SolveReport gmres(const LinearOperator& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, const GmresOptions& options,
                  const LinearOperator& preconditioner) {
  options.validate();
  const Eigen::Index n = b.size();
  if (x.size() != n) x = Eigen::VectorXd::Zero(n);
  const double b_norm = b.norm();
  if (b_norm == 0.0) {  // the solution of A x = 0 is x = 0 (A nonsingular)
    x.setZero();
    return {0, 0.0, true};
  }
  const int m = options.restart;
  Eigen::MatrixXd V(n, m + 1);                          // Arnoldi basis
  Eigen::MatrixXd Z(n, preconditioner ? m : 0);         // flexible: the preconditioned basis P V
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);  // Hessenberg matrix, rotated to triangular
  Eigen::VectorXd cs(m), sn(m), g(m + 1);               // Givens rotations and rotated residual
  int iterations = 0;
  Eigen::VectorXd r = b - A(x);
  double residual = r.norm() / b_norm;
  while (residual > options.tolerance && iterations < options.max_iterations) {
    const double beta = r.norm();
    V.col(0) = r / beta;
    g.setZero();
    g(0) = beta;
    int k = 0;
    // Arnoldi steps until the cycle is full, the cap is hit, or the estimated residual is small.
    while (k < m && iterations < options.max_iterations) {
      stop_if_interrupted();  // a safe point per iteration: the solve is abandoned whole
      Eigen::VectorXd w;
      if (preconditioner) {
        Z.col(k) = preconditioner(V.col(k));
        w = A(Z.col(k));
      } else {
        w = A(V.col(k));
      }
      ++iterations;
      for (int j = 0; j <= k; ++j) {
        H(j, k) = V.col(j).dot(w);
        w -= H(j, k) * V.col(j);
      }
      H(k + 1, k) = w.norm();
      // H(k+1, k) = 0: happy breakdown, the Krylov space holds the solution.
      if (H(k + 1, k) > 0.0) V.col(k + 1) = w / H(k + 1, k);
      for (int j = 0; j < k; ++j) {  // apply the earlier rotations to the new column
        const double t = cs(j) * H(j, k) + sn(j) * H(j + 1, k);
        H(j + 1, k) = -sn(j) * H(j, k) + cs(j) * H(j + 1, k);
        H(j, k) = t;
      }
      const double rho = std::hypot(H(k, k), H(k + 1, k));
      if (rho == 0.0) break;  // A is singular on the Krylov space: stop this cycle, restart from x
      cs(k) = H(k, k) / rho;
      sn(k) = H(k + 1, k) / rho;
      H(k, k) = rho;
      H(k + 1, k) = 0.0;
      g(k + 1) = -sn(k) * g(k);
      g(k) = cs(k) * g(k);
      ++k;
      if (std::abs(g(k)) <= options.tolerance * b_norm) break;  // also after a happy breakdown (g(k) = 0)
    }
    // x += V y (flexible: Z y) with H y = g on the k x k triangle.
    const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    x += (preconditioner ? Z : V).leftCols(k) * y;
    // |g(k)| is |b - A x| of the new x (the least-squares residual of the cycle): converged by it,
    // the solve ends without the operator application that recomputing the residual would cost.
    if (const double estimate = std::abs(g(k)) / b_norm; estimate <= options.tolerance) {
      residual = estimate;
      break;
    }
    r = b - A(x);
    residual = r.norm() / b_norm;
  }
  return {iterations, residual, residual <= options.tolerance};
}

std::string solve_trouble(const SolveReport& report, const std::string& method) {
  if (report.converged) return "";
  return "linear solve failed: " + method + " did not converge for eq. (2.2) (" + std::to_string(report.iterations) +
         " iterations, residual " + std::to_string(report.residual) + ")";
}

SolveReport gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, const GmresOptions& options) {
  if (A.rows() != A.cols() || A.rows() != b.size())
    throw std::invalid_argument("gmres: the matrix must be square and match b (got " + std::to_string(A.rows()) + " x " +
                                std::to_string(A.cols()) + ", b of size " + std::to_string(b.size()) + ")");
  return gmres([&A](const Eigen::VectorXd& v) -> Eigen::VectorXd { return A * v; }, b, x, options);
}

}  // namespace bendcap
