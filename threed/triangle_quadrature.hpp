#pragma once
// Quadrature rules on the unit triangle {xi, eta >= 0, xi + eta <= 1} (area 1/2), the parameter
// domain of the six-node elements of threed/mesh.hpp.

#include <vector>

namespace bendcap::threed {

/// Points and weights: integral over the unit triangle of g ~ sum_q weights[q] g(xi[q], eta[q]).
/// The weights sum to 1/2; the rule is exact for polynomials in (xi, eta) of total degree <= degree.
struct TriangleRule {
  std::vector<double> xi;
  std::vector<double> eta;
  std::vector<double> weights;
  int degree = 0;
  int size() const { return static_cast<int>(weights.size()); }
};

/// The cheapest rule here of polynomial degree >= order (order >= 0): the centroid (degree 1,
/// 1 point), the three-point rule (degree 2), Radon's seven-point rule (degree 5) and, above
/// degree 5, the collapsed (Duffy) Gauss-Legendre product rule with n = floor((order + 3) / 2)
/// points per direction.
TriangleRule triangle_rule(int order);

/// The collapsed Gauss-Legendre product rule with n points per direction (degree 2n - 2):
/// xi = u, eta = (1 - u) v with u, v Gauss points on [0, 1] and Jacobian (1 - u).
TriangleRule collapsed_gauss_rule(int n);

}  // namespace bendcap::threed
