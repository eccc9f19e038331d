#include "axisym/meridian_quadrature.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "common/quadrature.hpp"

namespace bendcap::axisym {
namespace {

void build_matrices(const MeridianBasis& basis, PointSet& set) {
  set.even = basis.evaluation(Parity::even, set.theta, 0);
  set.odd = basis.evaluation(Parity::odd, set.theta, 0);
  set.even_d1 = basis.evaluation(Parity::even, set.theta, 1);
  set.odd_d1 = basis.evaluation(Parity::odd, set.theta, 1);
}

// One interpolation: *out = *matrix * *values, for one of a PointSet's interpolation matrices
// [points x nodes] and node values [nodes].
struct Interpolation {
  const Eigen::MatrixXd* matrix;
  const Eigen::VectorXd* values;
  Eigen::VectorXd* out;
};

// Every interpolation of the list in one OpenMP loop over fixed blocks of rows of each.
void interpolate_all(std::span<const Interpolation> list) {
  constexpr Eigen::Index kBlock = 256;
  std::vector<std::pair<std::size_t, Eigen::Index>> tasks;  // (interpolation, first row of its block)
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Eigen::Index rows = list[k].matrix->rows();
    list[k].out->setZero(rows);
    for (Eigen::Index first = 0; first < rows; first += kBlock) tasks.emplace_back(k, first);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const auto [k, first] = tasks[t];
    const Interpolation& p = list[k];
    const Eigen::Index count = std::min(kBlock, p.matrix->rows() - first);
    p.out->segment(first, count).noalias() += p.matrix->middleRows(first, count) * *p.values;
  }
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

std::vector<SourcePoints> source_points(std::span<const PointSet* const> sets, const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& sigma, const Eigen::VectorXd* df_x,
                                        const Eigen::VectorXd* df_sigma) {
  std::vector<SourcePoints> out(sets.size());
  std::vector<Eigen::VectorXd> x_t(sets.size()), sigma_t(sets.size());
  std::vector<Interpolation> list;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const PointSet& set = *sets[k];
    SourcePoints& s = out[k];
    list.insert(list.end(), {{&set.even, &x, &s.x}, {&set.odd, &sigma, &s.sigma}, {&set.even_d1, &x, &x_t[k]},
                             {&set.odd_d1, &sigma, &sigma_t[k]}});
    if (df_x && df_sigma) list.insert(list.end(), {{&set.even, df_x, &s.df_x}, {&set.odd, df_sigma, &s.df_sigma}});
  }
  interpolate_all(list);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    SourcePoints& s = out[k];
    s.s_t = (x_t[k].array().square() + sigma_t[k].array().square()).sqrt();
    s.n_x = -sigma_t[k].cwiseQuotient(s.s_t);
    s.n_sigma = x_t[k].cwiseQuotient(s.s_t);
  }
  return out;
}

}  // namespace bendcap::axisym
