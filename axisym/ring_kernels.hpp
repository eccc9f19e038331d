#pragma once
// Axisymmetric ring Green's functions: the 3D Stokeslet and stresslet integrated over the
// azimuthal angle of a ring of point forces (Pozrikidis 1992, section 2.4). The axis of symmetry
// is x; points of the meridional plane are (x, sigma), sigma = distance from the axis >= 0.
// Axisymmetric vector fields have components (v_x, v_sigma).
//
// With the 3D kernels of common/stokes_green.hpp, for a ring source at x = (x, sigma) and a target
// x0 = (x0, sigma0):
//   int_0^{2 pi} G_ij f_j sigma dphi = M_ab(x0, x) f_b          (single layer, includes sigma)
//   int_0^{2 pi} T_jik n_k u_j sigma dphi = D_ab(x0, x) u_b      (double layer, includes sigma)
// so that u_a(x0) = -1/(8 pi mu) int M_ab f_b dl, dl the meridional arclength.
//
// Singular limit: as x -> x0 with sigma0 > 0, M_xx and M_ss behave as
// kRingLogCoefficient * ln|x - x0| + bounded, M_xs and M_sx stay bounded. On a smooth meridian D
// stays bounded (the log part of the 3D double layer points along e_phi, out of the meridional
// plane), and int D_{a x} dl = -4 pi delta_{a x} over a closed surface (translation along x).
// On the axis (sigma0 = 0) the kernels are bounded.
//
// The azimuthal integrals reduce to complete elliptic integrals K(k), E(k), with
//   k^2 = 4 sigma sigma0 / (xhat^2 + (sigma + sigma0)^2),  xhat = x - x0.
// K and E are evaluated from k'^2 = 1 - k^2 computed directly from the separation, so that they
// keep full precision as k -> 1, by one of (EllipticIntegrals, discretization.elliptic_integrals):
//  * agm: the arithmetic-geometric mean, vectorised with the rest of the kernel (the default);
//  * gsl: GSL's Carlson forms, K = R_F(0, k'^2, 1), E = K - k^2 R_D(0, k'^2, 1) / 3 (DLMF 19.25.1),
//    a function call per point that the loops cannot vectorise: the reference that the quick
//    suite holds agm to on every run (check elliptic-integrals-agm-gsl). GSL's
//    gsl_sf_ellint_Kcomp(k) is not used: it takes the modulus k and loses k' to cancellation
//    near the ring.

#include <Eigen/Core>

#include "axisym/parameters.hpp"

namespace bendcap::axisym {

/// Coefficient of ln|x - x0| in the diagonal of the ring single layer M (see above).
inline constexpr double kRingLogCoefficient = -2.0;

/// Complete elliptic integrals of the first and second kind, K(k) and E(k), for the parameter
/// k^2 and its complement k'^2 = 1 - k^2 (both given, so that k'^2 keeps its relative precision).
struct CompleteEllipticIntegrals {
  double K;
  double E;
};
CompleteEllipticIntegrals complete_elliptic_integrals(double k2, double kp2,
                                                     EllipticIntegrals method = EllipticIntegrals::agm);

/// Ring single-layer kernel M [2 x 2], rows = target component (x, sigma), columns = source.
Eigen::Matrix2d ring_single_layer(const Eigen::Vector2d& x0, const Eigen::Vector2d& x,
                                  EllipticIntegrals method = EllipticIntegrals::agm);

/// Ring double-layer kernel D [2 x 2] for the unit normal n = (n_x, n_sigma) at the source x.
Eigen::Matrix2d ring_double_layer(const Eigen::Vector2d& x0, const Eigen::Vector2d& x, const Eigen::Vector2d& n,
                                  EllipticIntegrals method = EllipticIntegrals::agm);

/// Source points of a meridian quadrature as a structure of arrays (views of the caller's storage):
/// positions (x, sigma) and unit normals (n_x, n_sigma; read by the double layer only).
struct RingSourceView {
  const double* x;
  const double* sigma;
  const double* n_x;
  const double* n_sigma;
};

/// sum over q in [begin, end) of M(x0, x_q) g_q, g = (g_x, g_sigma) the density at the points with
/// the quadrature weight included: the single layer of a range of points at one target, vectorized
/// over the points (the same M as ring_single_layer).
Eigen::Vector2d ring_single_layer_sum(const Eigen::Vector2d& x0, const RingSourceView& s, const double* g_x,
                                      const double* g_sigma, int begin, int end,
                                      EllipticIntegrals method = EllipticIntegrals::agm);

/// Where ring_double_layer_row writes the entries D_ab of each point.
struct RingKernelRow {
  double* xx;
  double* xs;
  double* sx;
  double* ss;
};
/// out.ab[q - begin] = weight[q] D_ab(x0, x_q) for q in [begin, end): the double-layer kernel of a range of
/// points at one target, vectorized over the points (the same D as ring_double_layer).
void ring_double_layer_row(const Eigen::Vector2d& x0, const RingSourceView& s, const double* weight, int begin, int end,
                           const RingKernelRow& out, EllipticIntegrals method = EllipticIntegrals::agm);

}  // namespace bendcap::axisym
