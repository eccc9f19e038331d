#pragma once
// Quadrature rules on the unit triangle {xi, eta >= 0, xi + eta <= 1} (area 1/2), the parameter
// domain of the six-node elements of threed/mesh.hpp.

#include <Eigen/Core>
#include <vector>

#include "common/quadrature.hpp"

namespace bendcap::threed {

/// Points and weights: integral over the unit triangle of g ~ sum_q weights[q] g(xi[q], eta[q]).
/// The polynomial rules' weights sum to 1/2 and they are exact for polynomials in (xi, eta) of total
/// degree <= degree; the polar rule (degree -1) is built for a 1/r singularity instead.
struct TriangleRule {
  std::vector<double> xi;
  std::vector<double> eta;
  std::vector<double> weights;
  int degree = -1;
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

/// `rule` with zero-weight copies of its first point appended up to a multiple of `width` points
/// (for loops in fixed vector blocks); the same integrals.
TriangleRule padded_rule(const TriangleRule& rule, int width);

/// A rule for integrands with a 1/r singularity at `centre` (a point of the closed unit triangle,
/// typically an element node), r = |L (xi - centre)| the distance in the metric G = L^T L (for an
/// element map x(xi, eta) with Jacobian J at the centre, G = J^T J and r ~ |x - x(centre)|).
/// The triangle is split into the sub-triangles (centre, A, B) over its edges AB not through the
/// centre; each is mapped by L, where polar coordinates (rho, psi) about the centre measure true
/// distance and angle, and integrated with n Gauss points in psi per angular panel of at most
/// 45 degrees and n in rho / rho_edge(psi). The polar Jacobian rho cancels the 1/r, so g r is
/// integrated as a smooth function. @param metric_factor L [2 x 2], upper triangular with det > 0
/// (the Cholesky factor of G); the identity gives plain polar coordinates in (xi, eta).
TriangleRule polar_triangle_rule(const Eigen::Vector2d& centre, const Eigen::Matrix2d& metric_factor, int n);

/// The same rule appended to `rule`, with `gauss` the n-point Gauss-Legendre rule on [0, 1]: for
/// callers that build many polar rules and keep the memory between them.
void append_polar_triangle_rule(const Eigen::Vector2d& centre, const Eigen::Matrix2d& metric_factor,
                                const QuadratureRule& gauss, TriangleRule& rule);

}  // namespace bendcap::threed
