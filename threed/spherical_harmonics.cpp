#include "threed/spherical_harmonics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/quadrature.hpp"
#include "common/row_block_product.hpp"

namespace bendcap::threed {
namespace {

int triangle_index(int l, int m) { return l * (l + 1) / 2 + m; }

// theta-derivative order and phi-derivative order of a Derivative.
std::pair<int, int> orders(SphericalHarmonics::Derivative d) {
  using D = SphericalHarmonics::Derivative;
  switch (d) {
    case D::value: return {0, 0};
    case D::theta: return {1, 0};
    case D::phi: return {0, 1};
    case D::theta_theta: return {2, 0};
    case D::theta_phi: return {1, 1};
    case D::phi_phi: return {0, 2};
  }
  return {0, 0};
}

// d^s/dphi^s of A cos(m phi) + B sin(m phi) = A' cos(m phi) + B' sin(m phi): (A', B').
void differentiate_in_phi(int s, int m, Eigen::MatrixXd& A, Eigen::MatrixXd& B) {
  if (s == 1) {
    Eigen::MatrixXd cos_part = m * B;
    B = -m * A;
    A = std::move(cos_part);
  } else if (s == 2) {
    A *= -double(m) * m, B *= -double(m) * m;
  }
}

}  // namespace

void normalized_legendre(int L, double x, double s, double* out) {
  out[0] = 0.5 / std::sqrt(std::numbers::pi);
  for (int m = 0; m <= L; ++m) {
    // Pbar_mm from Pbar_(m-1)(m-1), then upward in l at fixed m (stable for all x).
    if (m > 0) out[triangle_index(m, m)] = std::sqrt((2.0 * m + 1.0) / (2.0 * m)) * s * out[triangle_index(m - 1, m - 1)];
    if (m + 1 <= L) out[triangle_index(m + 1, m)] = std::sqrt(2.0 * m + 3.0) * x * out[triangle_index(m, m)];
    for (int l = m + 2; l <= L; ++l) {
      const double a = std::sqrt((4.0 * l * l - 1.0) / (double(l) * l - double(m) * m));
      const double b = std::sqrt((double(l - 1) * (l - 1) - double(m) * m) / (4.0 * (l - 1) * (l - 1) - 1.0));
      out[triangle_index(l, m)] = a * (x * out[triangle_index(l - 1, m)] - b * out[triangle_index(l - 2, m)]);
    }
  }
}

SphericalHarmonics::SphericalHarmonics(int degree) : SphericalHarmonics(degree, degree) {}

SphericalHarmonics::SphericalHarmonics(int degree, int grid_degree) : L_(degree) {
  if (grid_degree < 1 || grid_degree > 200)
    throw std::invalid_argument("spherical harmonic grid degree must be in 1..200 (got " + std::to_string(grid_degree) + ")");
  n_theta_ = 3 * (grid_degree + 1) / 2 + 1;
  n_phi_ = 2 * n_theta_;
  // N_theta Gauss rings integrate degree 2 N_theta - 1 exactly, so the products of two harmonics
  // of degree L (and the 2N_theta points of a ring their frequencies up to 2L) while L < N_theta.
  if (degree < 1 || degree >= n_theta_)
    throw std::invalid_argument("spherical harmonic degree must be in 1.." + std::to_string(n_theta_ - 1) +
                                " on the grid of degree " + std::to_string(grid_degree) + " (got " +
                                std::to_string(degree) + ")");
  const QuadratureRule rule = gauss_legendre_unit(n_theta_);
  theta_.resize(n_theta_), weight_.resize(n_theta_);
  for (auto& tables : legendre_) {
    tables.resize(L_ + 1);
    for (int m = 0; m <= L_; ++m) tables[m].resize(n_theta_, L_ - m + 1);
  }
  std::vector<double> P(triangle_index(L_, L_) + 1);
  for (int j = 0; j < n_theta_; ++j) {
    // Gauss-Legendre in x = cos(theta) on [-1, 1]: x = 2 t - 1, dx = 2 dt.
    const double x = 2.0 * rule.nodes[j] - 1.0, s = std::sqrt(std::max(0.0, 1.0 - x * x));
    theta_[j] = std::acos(x);
    weight_[j] = 2.0 * rule.weights[j] * 2.0 * std::numbers::pi / n_phi_;
    normalized_legendre(L_, x, s, P.data());
    for (int m = 0; m <= L_; ++m) {
      const double scale = m == 0 ? 1.0 : std::sqrt(2.0);
      for (int l = m; l <= L_; ++l) {
        const double p = P[triangle_index(l, m)];
        const double below = l - 1 >= m ? P[triangle_index(l - 1, m)] : 0.0;
        // sin(theta) dP_l^m/dtheta = l x P_l^m - (l + m) P_(l-1)^m, normalized; s > 0 off the poles.
        const double dp = (l * x * p - std::sqrt((2.0 * l + 1.0) * (double(l) * l - double(m) * m) / (2.0 * l - 1.0)) * below) / s;
        // The associated Legendre equation in theta.
        const double d2p = -(x / s) * dp - (l * (l + 1.0) - double(m) * m / (s * s)) * p;
        legendre_[0][m](j, l - m) = scale * p;
        legendre_[1][m](j, l - m) = scale * dp;
        legendre_[2][m](j, l - m) = scale * d2p;
      }
    }
  }
  trig_.resize(2 * (L_ + 1), n_phi_);
  for (int m = 0; m <= L_; ++m)
    for (int p = 0; p < n_phi_; ++p) {
      const double phi = 2.0 * std::numbers::pi * p / n_phi_;
      trig_(m, p) = std::cos(m * phi), trig_(L_ + 1 + m, p) = std::sin(m * phi);
    }
  trig_transpose_ = trig_.transpose();
}

Eigen::Matrix3Xd SphericalHarmonics::grid_points() const {
  Eigen::Matrix3Xd points(3, grid_size());
  for (int q = 0; q < grid_size(); ++q)
    points.col(q) << std::sin(theta(q)) * std::cos(phi(q)), std::sin(theta(q)) * std::sin(phi(q)), std::cos(theta(q));
  return points;
}

Eigen::MatrixXd SphericalHarmonics::synthesize(const Eigen::MatrixXd& coefficients, Derivative d) const {
  const auto [t, s] = orders(d);
  const Eigen::Index c = coefficients.cols();
  // Ring sums: for each m, A = Lambda_m C_m and B = Lambda_m S_m [N_theta x c], stored as columns
  // m and L + 1 + m. Each m writes its own columns; its work falls with m, hence the dynamic schedule.
  Eigen::MatrixXd ring(n_theta_ * c, 2 * (L_ + 1));
#pragma omp parallel for schedule(dynamic)
  for (int m = 0; m <= L_; ++m) {
    Eigen::MatrixXd C(L_ - m + 1, c), S = Eigen::MatrixXd::Zero(L_ - m + 1, c);
    for (int l = m; l <= L_; ++l) {
      C.row(l - m) = coefficients.row(index(l, m));
      if (m > 0) S.row(l - m) = coefficients.row(index(l, -m));
    }
    Eigen::MatrixXd A = legendre_[t][m] * C, B = legendre_[t][m] * S;
    differentiate_in_phi(s, m, A, B);
    ring.col(m) = A.reshaped();
    ring.col(L_ + 1 + m) = B.reshaped();
  }
  // Fourier sums on every ring: F((j, col), p).
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(ring.rows(), n_phi_);
  add_row_block_product(F, ring, trig_, 64);
  Eigen::MatrixXd values(grid_size(), c);
  for (Eigen::Index col = 0; col < c; ++col)
    for (int j = 0; j < n_theta_; ++j) values.col(col).segment(j * n_phi_, n_phi_) = F.row(j + n_theta_ * col).transpose();
  return values;
}

Eigen::MatrixXd SphericalHarmonics::analyze(const Eigen::MatrixXd& values, Derivative d) const {
  const auto [t, s] = orders(d);
  const Eigen::Index c = values.cols();
  Eigen::MatrixXd F(n_theta_ * c, n_phi_);
  for (Eigen::Index col = 0; col < c; ++col)
    for (int j = 0; j < n_theta_; ++j)
      F.row(j + n_theta_ * col) = weight_[j] * values.col(col).segment(j * n_phi_, n_phi_).transpose();
  Eigen::MatrixXd ring = Eigen::MatrixXd::Zero(F.rows(), 2 * (L_ + 1));  // columns m: cos, L + 1 + m: sin
  add_row_block_product(ring, F, trig_transpose_, 64);
  Eigen::MatrixXd coefficients(size(), c);
  // Each m writes its own rows (as in synthesize).
#pragma omp parallel for schedule(dynamic)
  for (int m = 0; m <= L_; ++m) {
    Eigen::MatrixXd A = ring.col(m).reshaped(n_theta_, c), B = ring.col(L_ + 1 + m).reshaped(n_theta_, c);
    // The adjoint of d^s/dphi^s is (-1)^s d^s/dphi^s on the trigonometric pair.
    differentiate_in_phi(s, m, A, B);
    if (s == 1) A = -A, B = -B;
    const Eigen::MatrixXd C = legendre_[t][m].transpose() * A, S = legendre_[t][m].transpose() * B;
    for (int l = m; l <= L_; ++l) {
      coefficients.row(index(l, m)) = C.row(l - m);
      if (m > 0) coefficients.row(index(l, -m)) = S.row(l - m);
    }
  }
  return coefficients;
}

Eigen::MatrixXd SphericalHarmonics::basis_at(const Eigen::Matrix3Xd& points) const {
  Eigen::MatrixXd Y(points.cols(), size());
  std::vector<double> P(triangle_index(L_, L_) + 1);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d u = points.col(i).normalized();
    const double s = std::hypot(u(0), u(1));
    // At a pole phi is arbitrary and every m > 0 harmonic vanishes (Pbar_lm ~ s^m).
    const double phi = std::atan2(u(1), u(0));
    normalized_legendre(L_, u(2), s, P.data());
    for (int l = 0; l <= L_; ++l) {
      Y(i, index(l, 0)) = P[triangle_index(l, 0)];
      for (int m = 1; m <= l; ++m) {
        const double p = std::sqrt(2.0) * P[triangle_index(l, m)];
        Y(i, index(l, m)) = p * std::cos(m * phi);
        Y(i, index(l, -m)) = p * std::sin(m * phi);
      }
    }
  }
  return Y;
}

}  // namespace bendcap::threed
