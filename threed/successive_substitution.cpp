#include "threed/successive_substitution.hpp"

namespace bendcap::threed {

SolveReport successive_substitution(const LinearOperator& K, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                    double tolerance, int max_iterations) {
  if (x.size() != b.size()) x = Eigen::VectorXd::Zero(b.size());
  SolveReport report{0, 0.0, false};
  while (report.iterations < max_iterations && !report.converged) {
    Eigen::VectorXd next = b + K(x);
    report.converged = (next - x).norm() <= tolerance * next.norm();
    x = std::move(next);
    ++report.iterations;
  }
  const double b_norm = b.norm();
  report.residual = (b - x + K(x)).norm() / (b_norm > 0.0 ? b_norm : 1.0);
  return report;
}

}  // namespace bendcap::threed
