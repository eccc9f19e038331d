#pragma once
// Quadrature points placed in the parameter plane of a six-node element, and put on the surface
// (or given a field's values) for one state of its nodes. A quadratic element is a polynomial of
// degree 2 in its local coordinates (xi, eta); written in the monomial basis
// m = (1, xi, eta, xi^2, xi eta, eta^2) once per element,
//   x(xi, eta) = C m,   x_xi = c1 + 2 c3 xi + c4 eta,   x_eta = c2 + c4 xi + 2 c5 eta,
// a point costs about half the multiply-adds of the six shape functions of threed/mesh.hpp and
// their derivatives (the same polynomial, to rounding). The boundary integrals keep only the placed
// points of their corrections, (xi, eta, w_uv): a third of the memory of the surface points, which
// each application computes again, element by element, into a workspace that stays in cache.

#include <Eigen/Core>
#include <cmath>

#include "threed/mesh.hpp"
#include "threed/stokes_sums.hpp"

namespace bendcap::threed {

/// Points in an element's parameter plane: local coordinates and the weight there (the rule's
/// weight times the Jacobian of the map onto the parameter triangle it was placed on).
struct PlacedPoints {
  PointArray xi, eta, w_uv;

  int size() const { return static_cast<int>(w_uv.size()); }
  void resize(size_t n) { xi.resize(n), eta.resize(n), w_uv.resize(n); }
  /// Empties the arrays, keeping their memory.
  void clear() { xi.clear(), eta.clear(), w_uv.clear(); }
};

/// A field over one element, quadratic in (xi, eta): c[i][j], component i, monomial j of
/// (1, xi, eta, xi^2, xi eta, eta^2).
struct QuadraticElement {
  double c[3][6];

  /// From the values at the six nodes [3 x 6], ordered as kLocalNodeCoordinates (vertices
  /// (0,0), (1,0), (0,1), then the mid-edge nodes (1/2,0), (1/2,1/2), (0,1/2)): the shape functions'
  /// polynomials N0 = 1 - 3 xi - 3 eta + 2 xi^2 + 4 xi eta + 2 eta^2, N1 = 2 xi^2 - xi,
  /// N2 = 2 eta^2 - eta, N3 = 4 xi - 4 xi^2 - 4 xi eta, N4 = 4 xi eta, N5 = 4 eta - 4 xi eta - 4 eta^2.
  explicit QuadraticElement(const Eigen::Matrix<double, 3, 6>& v) {
    for (int i = 0; i < 3; ++i) {
      const double v0 = v(i, 0), v1 = v(i, 1), v2 = v(i, 2), v3 = v(i, 3), v4 = v(i, 4), v5 = v(i, 5);
      c[i][0] = v0;
      c[i][1] = -3.0 * v0 - v1 + 4.0 * v3;
      c[i][2] = -3.0 * v0 - v2 + 4.0 * v5;
      c[i][3] = 2.0 * v0 + 2.0 * v1 - 4.0 * v3;
      c[i][4] = 4.0 * (v0 - v3 + v4 - v5);
      c[i][5] = 2.0 * v0 + 2.0 * v2 - 4.0 * v5;
    }
  }
};

/// The placed points [begin, end) of p on the surface of element X: position, unit normal
/// x_xi x x_eta / |x_xi x x_eta| and weight w_uv |x_xi x x_eta|, into out from index `first` on.
inline void map_to_surface(const QuadraticElement& X, const PlacedPoints& p, int begin, int end, QuadraturePoints& out,
                           int first) {
  double C[3][6];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j) C[i][j] = X.c[i][j];
  const double *XI = p.xi.data(), *ETA = p.eta.data(), *W_UV = p.w_uv.data();
  double *px = out.x.data() + first - begin, *py = out.y.data() + first - begin, *pz = out.z.data() + first - begin;
  double *pnx = out.nx.data() + first - begin, *pny = out.ny.data() + first - begin, *pnz = out.nz.data() + first - begin;
  double* pw = out.w.data() + first - begin;
#pragma omp simd
  for (int q = begin; q < end; ++q) {
    const double xi = XI[q], eta = ETA[q], xi2 = xi * xi, xe = xi * eta, eta2 = eta * eta;
    double x[3], t1[3], t2[3];
    for (int i = 0; i < 3; ++i) {
      x[i] = C[i][0] + C[i][1] * xi + C[i][2] * eta + C[i][3] * xi2 + C[i][4] * xe + C[i][5] * eta2;
      t1[i] = C[i][1] + 2.0 * C[i][3] * xi + C[i][4] * eta;
      t2[i] = C[i][2] + C[i][4] * xi + 2.0 * C[i][5] * eta;
    }
    const double ax = t1[1] * t2[2] - t1[2] * t2[1], ay = t1[2] * t2[0] - t1[0] * t2[2], az = t1[0] * t2[1] - t1[1] * t2[0];
    const double h = std::sqrt(ax * ax + ay * ay + az * az);  // area element |x_xi x x_eta|
    const double inv_h = 1.0 / h;
    px[q] = x[0], py[q] = x[1], pz[q] = x[2];
    pnx[q] = ax * inv_h, pny[q] = ay * inv_h, pnz[q] = az * inv_h;
    pw[q] = W_UV[q] * h;
  }
}

/// The field F at the placed points [begin, end) of p, into out from index `first` on.
inline void interpolate(const QuadraticElement& F, const PlacedPoints& p, int begin, int end, PointField& out,
                        int first) {
  double C[3][6];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j) C[i][j] = F.c[i][j];
  const double *XI = p.xi.data(), *ETA = p.eta.data();
  double *fx = out.x.data() + first - begin, *fy = out.y.data() + first - begin, *fz = out.z.data() + first - begin;
#pragma omp simd
  for (int q = begin; q < end; ++q) {
    const double xi = XI[q], eta = ETA[q], xi2 = xi * xi, xe = xi * eta, eta2 = eta * eta;
    double f[3];
    for (int i = 0; i < 3; ++i)
      f[i] = C[i][0] + C[i][1] * xi + C[i][2] * eta + C[i][3] * xi2 + C[i][4] * xe + C[i][5] * eta2;
    fx[q] = f[0], fy[q] = f[1], fz[q] = f[2];
  }
}

}  // namespace bendcap::threed
