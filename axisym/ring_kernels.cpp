#include "axisym/ring_kernels.hpp"

#include <gsl/gsl_sf_ellint.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace bendcap::axisym {
namespace {

// Everything before the public functions is inlined and its loops unrolled, so that the batch
// sums, the solvers' innermost loops, vectorize over the source points: no branch the compiler
// cannot turn into a select, no loop without a fixed trip count, no function-local static.
#define BENDCAP_INLINE [[gnu::always_inline]] inline
#define BENDCAP_UNROLL _Pragma("GCC unroll 32")

// Below this k^2 the moments come from their power series in k^2 (kSeriesTerms terms reach
// 0.1^22 ~ 1e-22 relative); above it from K and E, whose combination divides by k^(2j), j <= 3,
// amplifying rounding by at most 1e3. Both paths are accurate to ~1e-13 relative.
constexpr double kSeriesThreshold = 0.1;
constexpr int kSeriesTerms = 22;

// AGM(1, k') has converged to rounding after 9 iterations for every k'^2 >= 1e-30 (3 for
// k'^2 = 0.9, 6 for 1e-4, 7 for 1e-12): a fixed count, so that the loop vectorizes; further
// iterations leave a and the sum unchanged.
constexpr int kAgmIterations = 10;

// T[m][j] = int_0^{pi/2} cos^{2j}(t) (1 - k^2 sin^2 t)^{-m/2} dt for m = 1, 3, 5 (index mi = 0, 1, 2)
// and j < kMomentCount[mi], the powers the kernels need.
using HalfAngleMoments = std::array<std::array<double, 4>, 3>;
constexpr int kMomentCount[3] = {2, 3, 4};

// Power series: (1 - k^2 s)^{-m/2} = sum_n c_n k^{2n} s^n with c_n = (m/2)_n / n!, and
// int_0^{pi/2} sin^{2n} cos^{2j} = (pi/2) (2n-1)!! (2j-1)!! / (2n+2j)!!. The coefficients of
// T[m][j] as a polynomial in k^2, tabulated at compile time.
struct SeriesTable {
  double coefficient[3][4][kSeriesTerms] = {};
  constexpr SeriesTable() {
    for (int mi = 0; mi < 3; ++mi) {
      const double half_m = 0.5 * (2 * mi + 1);
      double beta_0j = 0.5 * std::numbers::pi;  // int cos^{2j}
      for (int j = 0; j < 4; ++j) {
        if (j > 0) beta_0j *= (2.0 * j - 1.0) / (2.0 * j);
        double beta = beta_0j, c = 1.0;
        for (int n = 0; n < kSeriesTerms; ++n) {
          coefficient[mi][j][n] = c * beta;
          c *= (half_m + n) / (n + 1.0);
          beta *= (2.0 * n + 1.0) / (2.0 * n + 2.0 * j + 2.0);
        }
      }
    }
  }
};
constexpr SeriesTable kSeries;

template <int orders>
BENDCAP_INLINE HalfAngleMoments half_angle_moments_series(double k2) {
  HalfAngleMoments T{};
  BENDCAP_UNROLL
  for (int mi = 0; mi < orders; ++mi) {
    BENDCAP_UNROLL
    for (int j = 0; j < kMomentCount[mi]; ++j) {
      double sum = kSeries.coefficient[mi][j][kSeriesTerms - 1];
      BENDCAP_UNROLL
      for (int n = kSeriesTerms - 2; n >= 0; --n) sum = sum * k2 + kSeries.coefficient[mi][j][n];  // Horner
      T[mi][j] = sum;
    }
  }
  return T;
}

BENDCAP_INLINE CompleteEllipticIntegrals agm_elliptic_integrals(double k2, double kp2) {
  // Arithmetic-geometric mean: a_0 = 1, b_0 = k', c_0 = k; K = pi / (2 a_inf),
  // E = K (1 - sum_n 2^(n-1) c_n^2).
  double a = 1.0, b = std::sqrt(kp2);
  double sum = 0.5 * k2, power = 0.5;
  BENDCAP_UNROLL
  for (int it = 0; it < kAgmIterations; ++it) {
    const double c = 0.5 * (a - b);
    const double next_b = std::sqrt(a * b);
    a = 0.5 * (a + b);
    b = next_b;
    power *= 2.0;
    sum += power * c * c;
  }
  const double K = 0.5 * std::numbers::pi / a;
  return {K, K * (1.0 - sum)};
}

// GSL's Carlson forms (DLMF 19.25.1): K = R_F(0, k'^2, 1), E = K - k^2 R_D(0, k'^2, 1) / 3. k'^2
// is kept above GSL's lower limit (5 DBL_MIN): k'^2 = 0 is the source point itself, where K
// diverges (never a quadrature point; the discarded path of the axis, k = 0, has k'^2 = 1).
inline CompleteEllipticIntegrals gsl_elliptic_integrals(double k2, double kp2) {
  const double y = std::max(kp2, 1e-300);
  const double K = gsl_sf_ellint_RF(0.0, y, 1.0, GSL_PREC_DOUBLE);
  return {K, K - k2 * gsl_sf_ellint_RD(0.0, y, 1.0, GSL_PREC_DOUBLE) / 3.0};
}

template <EllipticIntegrals method>
BENDCAP_INLINE CompleteEllipticIntegrals elliptic_integrals(double k2, double kp2) {
  if constexpr (method == EllipticIntegrals::gsl) {
    return gsl_elliptic_integrals(k2, kp2);
  } else {
    return agm_elliptic_integrals(k2, kp2);
  }
}

// Elliptic form: with w = 1 - k^2 sin^2 t, cos^2 t = (w - k'^2) / k^2, so T[m][j] is a sum of
// L_p = int_0^{pi/2} w^p dt for p = -5/2 .. 1/2:
//   L_{1/2} = E, L_{-1/2} = K, L_{-3/2} = E / k'^2, L_{-5/2} = [2 (2 - k^2) E - k'^2 K] / (3 k'^4).
// k'^2 is passed in, computed from the separation: near the ring (k -> 1) it keeps full relative
// precision, which 1 - k^2 would lose to cancellation.
template <int orders, EllipticIntegrals method>
BENDCAP_INLINE HalfAngleMoments half_angle_moments_elliptic(double k2, double kp2) {
  const CompleteEllipticIntegrals ke = elliptic_integrals<method>(k2, kp2);
  const double K = ke.K, E = ke.E;
  // L[idx] = L_{idx - 5/2}.
  const std::array<double, 4> L = {(2.0 * (2.0 - k2) * E - kp2 * K) / (3.0 * kp2 * kp2), E / kp2, K, E};
  constexpr double binom[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  const double inv_k2 = 1.0 / k2;
  HalfAngleMoments T{};
  BENDCAP_UNROLL
  for (int mi = 0; mi < orders; ++mi) {
    const int offset = 2 - mi;  // L index of p = -m/2
    double inv_k2j = 1.0;
    BENDCAP_UNROLL
    for (int j = 0; j < kMomentCount[mi]; ++j) {
      double sum = 0.0;
      double power = 1.0;  // (-k'^2)^{j-i}, built from i = j downwards
      BENDCAP_UNROLL
      for (int i = j; i >= 0; --i) {
        sum += binom[j][i] * power * L[offset + i];
        power *= -kp2;
      }
      T[mi][j] = sum * inv_k2j;
      inv_k2j *= inv_k2;
    }
  }
  return T;
}

// Azimuthal moments J[m][j] = int_0^{2 pi} (1 - cos phi)^j / r^m dphi for m = 1, 3, 5 and
// j = 0..3, r^2 = xhat^2 + sigma^2 + sigma0^2 - 2 sigma sigma0 cos phi. Powers of (1 - cos phi)
// rather than cos phi keep the kernels free of cancellation near the ring (k -> 1).
struct RingMoments {
  double J1[2];  // m = 1, j = 0..1
  double J3[3];  // m = 3, j = 0..2
  double J5[4];  // m = 5, j = 0..3 (zero for orders = 2)
};

// The moments for orders = 2 (m = 1, 3: the single layer) or 3 (also m = 5: the double layer). Both paths are computed and one is
// selected, so that the batch loops vectorize (on the axis, k = 0, the unselected elliptic path
// divides by zero; its result is discarded).
template <int orders, EllipticIntegrals method>
BENDCAP_INLINE RingMoments moments(double xhat, double sigma, double sigma0) {
  const double rho2 = xhat * xhat + (sigma + sigma0) * (sigma + sigma0);
  const double k2 = 4.0 * sigma * sigma0 / rho2;
  const double kp2 = (xhat * xhat + (sigma - sigma0) * (sigma - sigma0)) / rho2;  // 1 - k^2, exactly
  const HalfAngleMoments series = half_angle_moments_series<orders>(k2);
  const HalfAngleMoments elliptic = half_angle_moments_elliptic<orders, method>(k2, kp2);
  const bool use_series = k2 < kSeriesThreshold;
  // J[m][j] = 4 * 2^j * T[m][j] / rho^m  (phi = pi - 2t maps [0, 2 pi] onto four copies of [0, pi/2]).
  const double inv_rho = 1.0 / std::sqrt(rho2);
  const double inv_rho_m[3] = {inv_rho, inv_rho / rho2, inv_rho / (rho2 * rho2)};
  constexpr double four_two_j[4] = {4.0, 8.0, 16.0, 32.0};
  const auto J = [&](int mi, int j) {
    return orders > mi ? four_two_j[j] * (use_series ? series[mi][j] : elliptic[mi][j]) * inv_rho_m[mi] : 0.0;
  };
  return {{J(0, 0), J(0, 1)}, {J(1, 0), J(1, 1), J(1, 2)}, {J(2, 0), J(2, 1), J(2, 2), J(2, 3)}};
}

// A 2 x 2 ring kernel, rows = target component (x, sigma), columns = source component.
struct Kernel2 {
  double xx, xs, sx, ss;
  Eigen::Matrix2d matrix() const { return (Eigen::Matrix2d() << xx, xs, sx, ss).finished(); }
};

// The kernels from the moments, for xhat = x - x0 and delta = sigma - sigma0. With
// d = (xhat, sigma cos(phi) - sigma0, sigma sin(phi)), u = 1 - cos(phi), the target in the plane
// phi = 0 and axisymmetric source fields (v_x, v_s cos(phi), v_s sin(phi)):
//   d_y = delta - sigma u,   d . (0, cos, sin) = delta + sigma0 u.
BENDCAP_INLINE Kernel2 single_layer_from(const RingMoments& J, double xhat, double sigma, double sigma0) {
  const double delta = sigma - sigma0;
  return {sigma * (J.J1[0] + xhat * xhat * J.J3[0]), sigma * xhat * (delta * J.J3[0] + sigma0 * J.J3[1]),
          sigma * xhat * (delta * J.J3[0] - sigma * J.J3[1]),
          sigma * (J.J1[0] - J.J1[1] + delta * delta * (J.J3[0] - J.J3[1]) - sigma * sigma0 * J.J3[2])};
}

// T_jik n_k u_j = -6 (d.u)(d_i)(d.n) / r^5, each factor linear in u = 1 - cos(phi):
//   d . n = (xhat n_x + delta n_s) + sigma0 n_s u,
//   d_i:  i = x: xhat;  i = sigma: delta - sigma u,
//   d . u: coefficient of u_x: xhat; of u_s: delta + sigma0 u.
// A product of three such factors is a cubic in u, integrated against J5[0..3].
BENDCAP_INLINE Kernel2 double_layer_from(const RingMoments& J, double xhat, double sigma, double sigma0, double n_x,
                                         double n_sigma) {
  const double delta = sigma - sigma0;
  const double n0 = xhat * n_x + delta * n_sigma, n1 = sigma0 * n_sigma;
  // (a0 + a1 u)(b0 + b1 u)(n0 + n1 u) against the moments.
  const auto cubic = [&](double a0, double a1, double b0, double b1) {
    const double p0 = a0 * b0, p1 = a0 * b1 + a1 * b0, p2 = a1 * b1;
    return -6.0 * sigma *
           (p0 * n0 * J.J5[0] + (p0 * n1 + p1 * n0) * J.J5[1] + (p1 * n1 + p2 * n0) * J.J5[2] + p2 * n1 * J.J5[3]);
  };
  return {cubic(xhat, 0.0, xhat, 0.0), cubic(xhat, 0.0, delta, sigma0), cubic(delta, -sigma, xhat, 0.0),
          cubic(delta, -sigma, delta, sigma0)};
}

template <EllipticIntegrals method>
Eigen::Vector2d single_layer_sum(const Eigen::Vector2d& x0, const RingSourceView& s, const double* g_x,
                                 const double* g_sigma, int begin, int end) {
  const double x00 = x0(0), sigma0 = x0(1);
  const double *X = s.x, *S = s.sigma, *GX = g_x, *GS = g_sigma;
  double sum_x = 0.0, sum_s = 0.0;
#pragma omp simd reduction(+ : sum_x, sum_s)
  for (int q = begin; q < end; ++q) {
    const double xhat = X[q] - x00;
    const Kernel2 M = single_layer_from(moments<2, method>(xhat, S[q], sigma0), xhat, S[q], sigma0);
    sum_x += M.xx * GX[q] + M.xs * GS[q];
    sum_s += M.sx * GX[q] + M.ss * GS[q];
  }
  return {sum_x, sum_s};
}

template <EllipticIntegrals method>
void double_layer_row(const Eigen::Vector2d& x0, const RingSourceView& s, const double* weight, int begin, int end,
                      const RingKernelRow& out) {
  const double x00 = x0(0), sigma0 = x0(1);
  const double *X = s.x, *S = s.sigma, *NX = s.n_x, *NS = s.n_sigma, *W = weight;
#pragma omp simd
  for (int q = begin; q < end; ++q) {
    const double xhat = X[q] - x00;
    const Kernel2 D = double_layer_from(moments<3, method>(xhat, S[q], sigma0), xhat, S[q], sigma0, NX[q], NS[q]);
    const int k = q - begin;
    out.xx[k] = W[q] * D.xx, out.xs[k] = W[q] * D.xs, out.sx[k] = W[q] * D.sx, out.ss[k] = W[q] * D.ss;
  }
}

}  // namespace

CompleteEllipticIntegrals complete_elliptic_integrals(double k2, double kp2, EllipticIntegrals method) {
  return method == EllipticIntegrals::gsl ? gsl_elliptic_integrals(k2, kp2) : agm_elliptic_integrals(k2, kp2);
}

Eigen::Matrix2d ring_single_layer(const Eigen::Vector2d& x0, const Eigen::Vector2d& x, EllipticIntegrals method) {
  const double xhat = x(0) - x0(0);
  const RingMoments J = method == EllipticIntegrals::gsl ? moments<2, EllipticIntegrals::gsl>(xhat, x(1), x0(1))
                                                         : moments<2, EllipticIntegrals::agm>(xhat, x(1), x0(1));
  return single_layer_from(J, xhat, x(1), x0(1)).matrix();
}

Eigen::Matrix2d ring_double_layer(const Eigen::Vector2d& x0, const Eigen::Vector2d& x, const Eigen::Vector2d& n,
                                  EllipticIntegrals method) {
  const double xhat = x(0) - x0(0);
  const RingMoments J = method == EllipticIntegrals::gsl ? moments<3, EllipticIntegrals::gsl>(xhat, x(1), x0(1))
                                                         : moments<3, EllipticIntegrals::agm>(xhat, x(1), x0(1));
  return double_layer_from(J, xhat, x(1), x0(1), n(0), n(1)).matrix();
}

Eigen::Vector2d ring_single_layer_sum(const Eigen::Vector2d& x0, const RingSourceView& s, const double* g_x,
                                      const double* g_sigma, int begin, int end, EllipticIntegrals method) {
  return method == EllipticIntegrals::gsl ? single_layer_sum<EllipticIntegrals::gsl>(x0, s, g_x, g_sigma, begin, end)
                                          : single_layer_sum<EllipticIntegrals::agm>(x0, s, g_x, g_sigma, begin, end);
}

void ring_double_layer_row(const Eigen::Vector2d& x0, const RingSourceView& s, const double* weight, int begin, int end,
                           const RingKernelRow& out, EllipticIntegrals method) {
  if (method == EllipticIntegrals::gsl)
    double_layer_row<EllipticIntegrals::gsl>(x0, s, weight, begin, end, out);
  else
    double_layer_row<EllipticIntegrals::agm>(x0, s, weight, begin, end, out);
}

}  // namespace bendcap::axisym
