#include "common/ring_kernels.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace bendcap {
namespace {

// Below this k^2 the moments come from their power series in k^2 (kSeriesTerms terms reach
// 0.1^22 ~ 1e-22 relative); above it from K and E, whose combination divides by k^(2j), j <= 3,
// amplifying rounding by at most 1e3. Both paths are accurate to ~1e-13 relative.
constexpr double kSeriesThreshold = 0.1;
constexpr int kSeriesTerms = 22;

// T[m][j] = int_0^{pi/2} cos^{2j}(t) (1 - k^2 sin^2 t)^{-m/2} dt for m = 1, 3, 5 (index mi = 0, 1, 2)
// and j < kMomentCount[mi], the powers the kernels need.
using HalfAngleMoments = std::array<std::array<double, 4>, 3>;
constexpr int kMomentCount[3] = {2, 3, 4};

// Power series: (1 - k^2 s)^{-m/2} = sum_n c_n k^{2n} s^n with c_n = (m/2)_n / n!, and
// int_0^{pi/2} sin^{2n} cos^{2j} = (pi/2) (2n-1)!! (2j-1)!! / (2n+2j)!!. The coefficients of
// T[m][j] as a polynomial in k^2 are tabulated once.
struct SeriesTable {
  double coefficient[3][4][kSeriesTerms];
  SeriesTable() {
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

HalfAngleMoments half_angle_moments_series(double k2, int orders) {
  static const SeriesTable table;
  HalfAngleMoments T{};
  for (int mi = 0; mi < orders; ++mi) {
    for (int j = 0; j < kMomentCount[mi]; ++j) {
      const double* a = table.coefficient[mi][j];
      double sum = a[kSeriesTerms - 1];
      for (int n = kSeriesTerms - 2; n >= 0; --n) sum = sum * k2 + a[n];  // Horner
      T[mi][j] = sum;
    }
  }
  return T;
}

}  // namespace

CompleteEllipticIntegrals complete_elliptic_integrals(double k2, double kp2) {
  // Arithmetic-geometric mean: a_0 = 1, b_0 = k', c_0 = k; K = pi / (2 a_inf),
  // E = K (1 - sum_n 2^(n-1) c_n^2). Quadratic convergence: <= 7 iterations for k' >= 1e-12.
  double a = 1.0, b = std::sqrt(kp2);
  double sum = 0.5 * k2, power = 0.5;
  for (int it = 0; it < 12 && std::abs(a - b) > 1e-16 * a; ++it) {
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

namespace {

// Elliptic form: with w = 1 - k^2 sin^2 t, cos^2 t = (w - k'^2) / k^2, so T[m][j] is a sum of
// L_p = int_0^{pi/2} w^p dt for p = -5/2 .. 1/2:
//   L_{1/2} = E, L_{-1/2} = K, L_{-3/2} = E / k'^2, L_{-5/2} = [2 (2 - k^2) E - k'^2 K] / (3 k'^4).
// k'^2 is passed in, computed from the separation: near the ring (k -> 1) it keeps full relative
// precision, which 1 - k^2 would lose to cancellation.
HalfAngleMoments half_angle_moments_elliptic(double k2, double kp2, int orders) {
  const CompleteEllipticIntegrals ke = complete_elliptic_integrals(k2, kp2);
  const double K = ke.K, E = ke.E;
  // L[idx] = L_{idx - 5/2}.
  const std::array<double, 4> L = {(2.0 * (2.0 - k2) * E - kp2 * K) / (3.0 * kp2 * kp2), E / kp2, K, E};
  static constexpr double binom[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  HalfAngleMoments T{};
  for (int mi = 0; mi < orders; ++mi) {
    const int offset = 2 - mi;  // L index of p = -m/2
    double inv_k2j = 1.0;
    for (int j = 0; j < kMomentCount[mi]; ++j) {
      double sum = 0.0;
      double power = 1.0;  // (-k'^2)^{j-i}, built from i = j downwards
      for (int i = j; i >= 0; --i) {
        sum += binom[j][i] * power * L[offset + i];
        power *= -kp2;
      }
      T[mi][j] = sum * inv_k2j;
      inv_k2j /= k2;
    }
  }
  return T;
}

// Coefficients of a polynomial in u = 1 - cos(phi), lowest degree first.
using Cubic = std::array<double, 4>;
Cubic product(double a0, double a1, double b0, double b1, double c0, double c1) {
  const double p0 = a0 * b0, p1 = a0 * b1 + a1 * b0, p2 = a1 * b1;
  return {p0 * c0, p0 * c1 + p1 * c0, p1 * c1 + p2 * c0, p2 * c1};
}

}  // namespace

RingMoments ring_moments(double xhat, double sigma, double sigma0, RingMomentSet set) {
  const int orders = set == RingMomentSet::single_layer ? 2 : 3;
  const double rho2 = xhat * xhat + (sigma + sigma0) * (sigma + sigma0);
  const double k2 = 4.0 * sigma * sigma0 / rho2;
  const double kp2 = (xhat * xhat + (sigma - sigma0) * (sigma - sigma0)) / rho2;  // 1 - k^2, exactly
  const HalfAngleMoments T =
      k2 < kSeriesThreshold ? half_angle_moments_series(k2, orders) : half_angle_moments_elliptic(k2, kp2, orders);
  // J[m][j] = 4 * 2^j * T[m][j] / rho^m  (phi = pi - 2t maps [0, 2 pi] onto four copies of [0, pi/2]).
  const double inv_rho = 1.0 / std::sqrt(rho2);
  const double inv_rho3 = inv_rho / rho2;
  const double inv_rho5 = inv_rho3 / rho2;
  RingMoments J{};
  for (int j = 0; j < 2; ++j) J.J1[j] = 4.0 * std::ldexp(T[0][j], j) * inv_rho;
  for (int j = 0; j < 3; ++j) J.J3[j] = 4.0 * std::ldexp(T[1][j], j) * inv_rho3;
  if (orders == 3)
    for (int j = 0; j < 4; ++j) J.J5[j] = 4.0 * std::ldexp(T[2][j], j) * inv_rho5;
  return J;
}

namespace {

// The kernels from the moments, for xhat = x - x0 and delta = sigma - sigma0. With
// d = (xhat, sigma cos(phi) - sigma0, sigma sin(phi)), u = 1 - cos(phi), the target in the plane
// phi = 0 and axisymmetric source fields (v_x, v_s cos(phi), v_s sin(phi)):
//   d_y = delta - sigma u,   d . (0, cos, sin) = delta + sigma0 u.
Eigen::Matrix2d single_layer_from(const RingMoments& J, double xhat, double sigma, double sigma0) {
  const double delta = sigma - sigma0;
  Eigen::Matrix2d M;
  M(0, 0) = sigma * (J.J1[0] + xhat * xhat * J.J3[0]);
  M(0, 1) = sigma * xhat * (delta * J.J3[0] + sigma0 * J.J3[1]);
  M(1, 0) = sigma * xhat * (delta * J.J3[0] - sigma * J.J3[1]);
  M(1, 1) = sigma * (J.J1[0] - J.J1[1] + delta * delta * (J.J3[0] - J.J3[1]) - sigma * sigma0 * J.J3[2]);
  return M;
}

// T_jik n_k u_j = -6 (d.u)(d_i)(d.n) / r^5, each factor linear in u = 1 - cos(phi):
//   d . n = (xhat n_x + delta n_s) + sigma0 n_s u,
//   d_i:  i = x: xhat;  i = sigma: delta - sigma u,
//   d . u: coefficient of u_x: xhat; of u_s: delta + sigma0 u.
Eigen::Matrix2d double_layer_from(const RingMoments& J, double xhat, double sigma, double sigma0,
                                  const Eigen::Vector2d& n) {
  const double delta = sigma - sigma0;
  const double n0 = xhat * n(0) + delta * n(1);
  const double n1 = sigma0 * n(1);
  const double target[2][2] = {{xhat, 0.0}, {delta, -sigma}};
  const double source[2][2] = {{xhat, 0.0}, {delta, sigma0}};
  Eigen::Matrix2d D;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const Cubic p = product(target[a][0], target[a][1], source[b][0], source[b][1], n0, n1);
      D(a, b) = -6.0 * sigma * (p[0] * J.J5[0] + p[1] * J.J5[1] + p[2] * J.J5[2] + p[3] * J.J5[3]);
    }
  }
  return D;
}

}  // namespace

Eigen::Matrix2d ring_single_layer(const Eigen::Vector2d& x0, const Eigen::Vector2d& x) {
  const double xhat = x(0) - x0(0);
  return single_layer_from(ring_moments(xhat, x(1), x0(1), RingMomentSet::single_layer), xhat, x(1), x0(1));
}

Eigen::Matrix2d ring_double_layer(const Eigen::Vector2d& x0, const Eigen::Vector2d& x, const Eigen::Vector2d& n) {
  const double xhat = x(0) - x0(0);
  return double_layer_from(ring_moments(xhat, x(1), x0(1), RingMomentSet::all), xhat, x(1), x0(1), n);
}

RingKernelPair ring_kernel_pair(const Eigen::Vector2d& x0, const Eigen::Vector2d& x, const Eigen::Vector2d& n) {
  const double xhat = x(0) - x0(0);
  const RingMoments J = ring_moments(xhat, x(1), x0(1), RingMomentSet::all);
  return {single_layer_from(J, xhat, x(1), x0(1)), double_layer_from(J, xhat, x(1), x0(1), n)};
}

}  // namespace bendcap
