#pragma once
// Fixed quadrature rules on the unit interval [0, 1].

#include <vector>

namespace bendcap {

/// Nodes and weights of a rule on [0, 1]: integral ~ sum_i weights[i] * g(nodes[i]).
struct QuadratureRule {
  std::vector<double> nodes;
  std::vector<double> weights;
  int size() const { return static_cast<int>(nodes.size()); }
};

/// n-point Gauss-Legendre rule on [0, 1] (GSL tables), exact for polynomials of degree 2n-1.
QuadratureRule gauss_legendre_unit(int n);

/// n-point Gauss rule for the weight -ln(t) on [0, 1]:
///   integral_0^1 -ln(t) g(t) dt ~ sum_i weights[i] g(nodes[i]),
/// exact for polynomials g of degree 2n-1. Used to integrate the logarithmic singularity of the
/// ring kernels on the element that holds the collocation point. Built by the modified Chebyshev
/// algorithm from moments against shifted Legendre polynomials (well conditioned, Gautschi 1982),
/// then Golub-Welsch.
QuadratureRule gauss_log_unit(int n);

}  // namespace bendcap
