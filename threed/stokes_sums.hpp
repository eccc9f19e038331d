#pragma once
// The inner loops of the boundary integrals: sums of the Stokeslet and the stresslet of
// common/stokes_green.hpp over a range of quadrature points, for one target. The points are stored
// as structure of arrays so that the loops vectorize (SIMD over points); everything else in
// threed/boundary_integral.cpp only decides which ranges each target sums.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// Quadrature points on the surface, structure of arrays: position, outward unit normal, weight
/// (rule weight times area element) and the local coordinates (xi, eta) in the point's element.
struct QuadraturePoints {
  std::vector<double> x, y, z;
  std::vector<double> nx, ny, nz;
  std::vector<double> w;
  std::vector<double> xi, eta;

  int size() const { return static_cast<int>(w.size()); }
  /// Empties the arrays, keeping their memory for the next state.
  void clear() {
    for (std::vector<double>* v : {&x, &y, &z, &nx, &ny, &nz, &w, &xi, &eta}) v->clear();
  }
  void push_back(const Eigen::Vector3d& position, const Eigen::Vector3d& normal, double weight, double xi_q,
                 double eta_q) {
    x.push_back(position(0)), y.push_back(position(1)), z.push_back(position(2));
    nx.push_back(normal(0)), ny.push_back(normal(1)), nz.push_back(normal(2));
    w.push_back(weight);
    xi.push_back(xi_q), eta.push_back(eta_q);
  }
};

/// A vector field at quadrature points, structure of arrays.
struct PointField {
  std::vector<double> x, y, z;
  void resize(size_t n) { x.resize(n), y.resize(n), z.resize(n); }
};

/// The field f at the points [begin, end) of p, interpolated from the six node values of their
/// element: f(p) = sum_k N_k(p) f(node_k). @param element_values [3 x 6] the element's node values.
inline void interpolate(const QuadraturePoints& p, int begin, int end, const Eigen::Matrix<double, 3, 6>& element_values,
                        PointField& out) {
  for (int q = begin; q < end; ++q) {
    const Eigen::Vector3d f = element_values * shape_functions(p.xi[q], p.eta[q]).row(0).transpose();
    out.x[q] = f(0), out.y[q] = f(1), out.z[q] = f(2);
  }
}

/// sum over q in [begin, end) of w_q G(x_q - x0) f_q, with G = I / r + d d / r^3 (d = x_q - x0).
/// The points never coincide with x0 (singular elements use interior points only).
inline Eigen::Vector3d stokeslet_sum(const QuadraturePoints& p, const PointField& f, int begin, int end,
                                     const Eigen::Vector3d& x0) {
  const double *X = p.x.data(), *Y = p.y.data(), *Z = p.z.data(), *W = p.w.data();
  const double *FX = f.x.data(), *FY = f.y.data(), *FZ = f.z.data();
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2);
  double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
  for (int q = begin; q < end; ++q) {
    const double dx = X[q] - x0x, dy = Y[q] - x0y, dz = Z[q] - x0z;
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double inv_r = 1.0 / std::sqrt(r2);
    const double w_r = W[q] * inv_r;
    const double d_dot_f_r2 = (dx * FX[q] + dy * FY[q] + dz * FZ[q]) * (inv_r * inv_r);
    sx += w_r * (FX[q] + dx * d_dot_f_r2);
    sy += w_r * (FY[q] + dy * d_dot_f_r2);
    sz += w_r * (FZ[q] + dz * d_dot_f_r2);
  }
  return {sx, sy, sz};
}

/// sum over q in [begin, end) of w_q K(x_q - x0) (u_q - u0), K_ij = T_ijk n_k = -6 d_i d_j (d.n) / r^5.
inline Eigen::Vector3d stresslet_sum(const QuadraturePoints& p, const PointField& u, int begin, int end,
                                     const Eigen::Vector3d& x0, const Eigen::Vector3d& u0) {
  const double *X = p.x.data(), *Y = p.y.data(), *Z = p.z.data(), *W = p.w.data();
  const double *NX = p.nx.data(), *NY = p.ny.data(), *NZ = p.nz.data();
  const double *UX = u.x.data(), *UY = u.y.data(), *UZ = u.z.data();
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2), u0x = u0(0), u0y = u0(1), u0z = u0(2);
  double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
  for (int q = begin; q < end; ++q) {
    const double dx = X[q] - x0x, dy = Y[q] - x0y, dz = Z[q] - x0z;
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double inv_r = 1.0 / std::sqrt(r2);
    const double inv_r2 = inv_r * inv_r;
    const double d_dot_n = dx * NX[q] + dy * NY[q] + dz * NZ[q];
    const double d_dot_v = dx * (UX[q] - u0x) + dy * (UY[q] - u0y) + dz * (UZ[q] - u0z);
    const double c = -6.0 * W[q] * d_dot_n * d_dot_v * (inv_r2 * inv_r2 * inv_r);
    sx += c * dx;
    sy += c * dy;
    sz += c * dz;
  }
  return {sx, sy, sz};
}

}  // namespace bendcap::threed
