#pragma once
// Free-space Green's functions of three-dimensional Stokes flow, in the normalisation of
// Pozrikidis (1992) used by eq. (2.2) of [Pozrikidis2001]:
//   u_i(x0) = -1/(8 pi mu) int G_ij(x0, x) f_j(x) dS(x)         (Stokeslet, lambda = 1)
//   G_ij = delta_ij / r + d_i d_j / r^3,     T_ijk = -6 d_i d_j d_k / r^5,
// with d = x - x0 (integration point minus target), r = |d|. Pure functions of the separation.

#include <Eigen/Core>

namespace bendcap {

/// Stokeslet G(d) [3 x 3]; d = x - x0. Singular at d = 0 (not guarded: callers never pass 0).
inline Eigen::Matrix3d stokeslet(const Eigen::Vector3d& d) {
  const double r2 = d.squaredNorm();
  const double inv_r = 1.0 / std::sqrt(r2);
  const double inv_r3 = inv_r / r2;
  return Eigen::Matrix3d::Identity() * inv_r + (d * d.transpose()) * inv_r3;
}

/// Stresslet contracted with a normal: K_ij = T_ijk(d) n_k = -6 d_i d_j (d.n) / r^5 [3 x 3].
/// Symmetric in i, j. The double-layer integral of eq. (2.2) is int u_j T_jik n_k dS = int K_ij u_j dS.
inline Eigen::Matrix3d stresslet_dot_normal(const Eigen::Vector3d& d, const Eigen::Vector3d& n) {
  const double r2 = d.squaredNorm();
  const double inv_r5 = 1.0 / (r2 * r2 * std::sqrt(r2));
  return (-6.0 * d.dot(n) * inv_r5) * (d * d.transpose());
}

}  // namespace bendcap
