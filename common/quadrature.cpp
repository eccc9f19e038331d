#include "common/quadrature.hpp"

#include <gsl/gsl_integration.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace bendcap {

QuadratureRule gauss_legendre_unit(int n) {
  if (n < 1) throw std::invalid_argument("gauss_legendre_unit: n must be >= 1 (got " + std::to_string(n) + ")");
  std::unique_ptr<gsl_integration_glfixed_table, decltype(&gsl_integration_glfixed_table_free)> table(
      gsl_integration_glfixed_table_alloc(static_cast<size_t>(n)), &gsl_integration_glfixed_table_free);
  QuadratureRule rule;
  for (int i = 0; i < n; ++i) {
    double x = 0.0;
    double w = 0.0;
    gsl_integration_glfixed_point(0.0, 1.0, static_cast<size_t>(i), &x, &w, table.get());
    rule.nodes.push_back(x);
    rule.weights.push_back(w);
  }
  return rule;
}

QuadratureRule gauss_log_unit(int n) {
  if (n < 1 || n > 40) throw std::invalid_argument("gauss_log_unit: n must be in 1..40 (got " + std::to_string(n) + ")");
  // Monic shifted Legendre polynomials p_k on [0, 1]: p_{k+1} = (t - a_k) p_k - b_k p_{k-1},
  // a_k = 1/2, b_k = k^2 / (4 (4k^2 - 1)).
  const int m = 2 * n;
  auto a = [](int) { return 0.5; };
  auto b = [](int k) { return k == 0 ? 0.0 : double(k) * k / (4.0 * (4.0 * k * k - 1.0)); };
  // Modified moments nu_k = int_0^1 -ln(t) p_k(t) dt. For the standard shifted Legendre P*_k
  // (P*_k(1) = 1) the moments are 1 (k = 0) and (-1)^k / (k (k+1)); p_k = P*_k (k!)^2 / (2k)!.
  std::vector<double> nu(m);
  double monic_scale = 1.0;  // (k!)^2 / (2k)!
  for (int k = 0; k < m; ++k) {
    if (k > 0) monic_scale *= double(k) * k / ((2.0 * k - 1.0) * (2.0 * k));
    const double standard = (k == 0) ? 1.0 : ((k % 2 == 0) ? 1.0 : -1.0) / (double(k) * (k + 1));
    nu[k] = standard * monic_scale;
  }
  // Modified Chebyshev algorithm: recurrence coefficients alpha_k, beta_k of the polynomials
  // orthogonal with respect to -ln(t) dt.
  std::vector<double> alpha(n), beta(n);
  std::vector<double> sigma_prev(m, 0.0), sigma(nu);
  alpha[0] = a(0) + nu[1] / nu[0];
  beta[0] = nu[0];
  for (int k = 1; k < n; ++k) {
    std::vector<double> sigma_next(m, 0.0);
    for (int l = k; l < m - k; ++l) {
      sigma_next[l] = sigma[l + 1] - (alpha[k - 1] - a(l)) * sigma[l] - beta[k - 1] * sigma_prev[l] +
                      b(l) * sigma[l - 1];
    }
    alpha[k] = a(k) + sigma_next[k + 1] / sigma_next[k] - sigma[k] / sigma[k - 1];
    beta[k] = sigma_next[k] / sigma[k - 1];
    sigma_prev = std::move(sigma);
    sigma = std::move(sigma_next);
  }
  // Golub-Welsch: nodes are the eigenvalues of the Jacobi matrix, weights beta_0 v_0^2.
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) jacobi(k, k) = alpha[k];
  for (int k = 1; k < n; ++k) jacobi(k, k - 1) = jacobi(k - 1, k) = std::sqrt(beta[k]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
  QuadratureRule rule;
  for (int i = 0; i < n; ++i) {
    rule.nodes.push_back(eig.eigenvalues()(i));
    const double v0 = eig.eigenvectors()(0, i);
    rule.weights.push_back(beta[0] * v0 * v0);
  }
  return rule;
}

}  // namespace bendcap
