#include "threed/triangle_quadrature.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/quadrature.hpp"

namespace bendcap::threed {
namespace {

constexpr int kRadonDegree = 5;

void add_point(TriangleRule& rule, double xi, double eta, double weight) {
  rule.xi.push_back(xi);
  rule.eta.push_back(eta);
  rule.weights.push_back(weight);
}

/// The three points of the orbit (a, a), (1 - 2a, a), (a, 1 - 2a), each with the given weight.
void add_orbit(TriangleRule& rule, double a, double weight) {
  add_point(rule, a, a, weight);
  add_point(rule, 1.0 - 2.0 * a, a, weight);
  add_point(rule, a, 1.0 - 2.0 * a, weight);
}

TriangleRule centroid_rule() {
  TriangleRule rule;
  rule.degree = 1;
  add_point(rule, 1.0 / 3.0, 1.0 / 3.0, 0.5);
  return rule;
}

TriangleRule three_point_rule() {
  TriangleRule rule;
  rule.degree = 2;
  add_orbit(rule, 1.0 / 6.0, 1.0 / 6.0);
  return rule;
}

/// Radon (1948): the centroid and two three-point orbits, degree 5. Weights relative to the
/// area: 9/40 and (155 -+ sqrt 15)/1200 at a = (6 -+ sqrt 15)/21.
TriangleRule radon_rule() {
  const double s15 = std::sqrt(15.0);
  TriangleRule rule;
  rule.degree = kRadonDegree;
  add_point(rule, 1.0 / 3.0, 1.0 / 3.0, 0.5 * 9.0 / 40.0);
  add_orbit(rule, (6.0 - s15) / 21.0, 0.5 * (155.0 - s15) / 1200.0);
  add_orbit(rule, (6.0 + s15) / 21.0, 0.5 * (155.0 + s15) / 1200.0);
  return rule;
}

}  // namespace

TriangleRule collapsed_gauss_rule(int n) {
  if (n < 1) throw std::invalid_argument("collapsed_gauss_rule: n must be >= 1 (got " + std::to_string(n) + ")");
  const QuadratureRule gauss = gauss_legendre_unit(n);
  TriangleRule rule;
  // xi^p eta^q becomes u^p (1 - u)^(q + 1) v^q: degree p + q + 1 <= 2n - 1 in u.
  rule.degree = 2 * n - 2;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = gauss.nodes[i], v = gauss.nodes[j];
      add_point(rule, u, (1.0 - u) * v, gauss.weights[i] * gauss.weights[j] * (1.0 - u));
    }
  return rule;
}

TriangleRule triangle_rule(int order) {
  if (order < 0) throw std::invalid_argument("triangle rule order must be >= 0 (got " + std::to_string(order) + ")");
  if (order <= 1) return centroid_rule();
  if (order == 2) return three_point_rule();
  if (order <= kRadonDegree) return radon_rule();
  return collapsed_gauss_rule((order + 3) / 2);
}

}  // namespace bendcap::threed
