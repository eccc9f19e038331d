#include "axisym/meridian_quadrature.hpp"

#include "common/quadrature.hpp"
#include "common/row_block_product.hpp"

namespace bendcap::axisym {
namespace {

void build_matrices(const MeridianBasis& basis, PointSet& set) {
  set.even = basis.evaluation(Parity::even, set.theta, 0);
  set.odd = basis.evaluation(Parity::odd, set.theta, 0);
  set.even_d1 = basis.evaluation(Parity::even, set.theta, 1);
  set.odd_d1 = basis.evaluation(Parity::odd, set.theta, 1);
}

}  // namespace

PointSet gauss_points(const MeridianBasis& basis, int points, int subdivisions) {
  const QuadratureRule rule = gauss_legendre_unit(points);
  const double element = basis.theta(1) - basis.theta(0);
  const double part = element / subdivisions;
  PointSet set;
  set.per_element = points * subdivisions;
  for (int e = 0; e < basis.intervals(); ++e) {
    for (int p = 0; p < subdivisions; ++p) {
      for (int i = 0; i < rule.size(); ++i) {
        set.theta.push_back(basis.theta(e) + part * (p + rule.nodes[i]));
        set.weight.push_back(part * rule.weights[i]);
      }
    }
  }
  build_matrices(basis, set);
  return set;
}

PointSet log_points(const MeridianBasis& basis, int points, bool singular_at_start) {
  const QuadratureRule rule = gauss_log_unit(points);
  const double element = basis.theta(1) - basis.theta(0);
  PointSet set;
  set.per_element = points;
  for (int e = 0; e < basis.intervals(); ++e) {
    for (int i = 0; i < rule.size(); ++i) {
      const double t = rule.nodes[i] * element;
      set.theta.push_back(singular_at_start ? basis.theta(e) + t : basis.theta(e + 1) - t);
      set.weight.push_back(element * rule.weights[i]);
    }
  }
  build_matrices(basis, set);
  return set;
}

Eigen::VectorXd interpolate(const Eigen::MatrixXd& matrix, const Eigen::VectorXd& values) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(matrix.rows());
  add_row_block_product(out, matrix, values, 256);
  return out;
}

SourcePoints source_points(const PointSet& set, const Eigen::VectorXd& x, const Eigen::VectorXd& sigma) {
  SourcePoints s;
  s.x = interpolate(set.even, x);
  s.sigma = interpolate(set.odd, sigma);
  const Eigen::VectorXd x_t = interpolate(set.even_d1, x);
  const Eigen::VectorXd sigma_t = interpolate(set.odd_d1, sigma);
  s.s_t = (x_t.array().square() + sigma_t.array().square()).sqrt();
  s.n_x = -sigma_t.cwiseQuotient(s.s_t);
  s.n_sigma = x_t.cwiseQuotient(s.s_t);
  return s;
}

}  // namespace bendcap::axisym
