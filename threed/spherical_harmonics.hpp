#pragma once
// Real orthonormal spherical harmonics up to degree L on the unit sphere, and the transforms
// between their coefficients and values on a Gauss grid: theta_j at the Gauss-Legendre nodes of
// cos(theta) (no point at a pole), phi_p = 2 pi p / N_phi. The basis, for l = 0..L:
//   Y_l0 = Pbar_l0(cos theta),  Y_lm = sqrt(2) Pbar_lm(cos theta) cos(m phi),
//   Y_l,-m = sqrt(2) Pbar_lm(cos theta) sin(m phi)   (m = 1..l),
// with Pbar_lm = sqrt((2l + 1)/(4 pi) (l - m)!/(l + m)!) P_l^m (no Condon-Shortley phase), so
// that int Y_k Y_k' dOmega = delta_kk'. Coefficient k = l^2 + l + m.
//
// The transforms are separable (a Legendre sum per ring and order m, then a Fourier sum per
// ring), O(L^3) each. The grid has N_theta = 3(L + 1)/2 + 1 rings and N_phi = 2 N_theta points a
// ring, so that analyze() integrates exactly a degree-L harmonic times any field of degree up to
// 2L: the 3/2 rule that keeps the products of the membrane mechanics from aliasing onto the
// retained degrees.

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <vector>

namespace bendcap::threed {

class SphericalHarmonics {
 public:
  /// The derivatives synthesize() and analyze() take, in spherical coordinates (theta, phi).
  enum class Derivative { value, theta, phi, theta_theta, theta_phi, phi_phi };

  explicit SphericalHarmonics(int degree);
  /// Degree `degree` on the grid of degree `grid_degree`: a series of higher degree than the grid's
  /// own on the same points (analyze() is then exact for fields of degree up to
  /// 2 N_theta - 1 - degree). std::invalid_argument unless 1 <= degree < N_theta, where the basis is
  /// orthonormal on the grid.
  SphericalHarmonics(int degree, int grid_degree);

  int degree() const { return L_; }
  /// (L + 1)^2 coefficients.
  int size() const { return (L_ + 1) * (L_ + 1); }
  static int index(int l, int m) { return l * l + l + m; }

  int rings() const { return n_theta_; }
  int ring_points() const { return n_phi_; }
  /// N_theta N_phi grid points, ring by ring: point q = j N_phi + p.
  int grid_size() const { return n_theta_ * n_phi_; }
  double theta(int q) const { return theta_[q / n_phi_]; }
  double phi(int q) const { return 2.0 * std::numbers::pi * (q % n_phi_) / n_phi_; }
  /// The quadrature weight of grid point q for int f dOmega (dOmega = sin theta dtheta dphi).
  double weight(int q) const { return weight_[q / n_phi_]; }
  /// The grid points as unit vectors [3 x grid_size].
  Eigen::Matrix3Xd grid_points() const;

  /// Values on the grid [grid_size x c] of the derivative d of the series with coefficients
  /// [size x c] (one series per column).
  Eigen::MatrixXd synthesize(const Eigen::MatrixXd& coefficients, Derivative d) const;

  /// The adjoint of synthesize() under the grid quadrature: coefficient k of column c is
  ///   sum_q weight(q) f(q, c) (d Y_k)(q),
  /// which for d = value is the L2 projection onto degree L (exact for fields of degree up to
  /// 2 N_theta - 1 - L: 2L + 3 and more on the grid of the series' own degree).
  /// values [grid_size x c], result [size x c].
  Eigen::MatrixXd analyze(const Eigen::MatrixXd& values, Derivative d) const;

  /// Y_k at the unit vectors `points` [3 x n]: [n x size]. Well defined at the poles.
  Eigen::MatrixXd basis_at(const Eigen::Matrix3Xd& points) const;

 private:
  int L_;
  int n_theta_, n_phi_;
  std::vector<double> theta_, weight_;
  /// legendre_[t][m]: [N_theta x (L - m + 1)], the t-th theta-derivative of sqrt(2 - delta_m0)
  /// Pbar_lm(cos theta_j), column l - m.
  std::array<std::vector<Eigen::MatrixXd>, 3> legendre_;
  Eigen::MatrixXd trig_;            ///< [2(L + 1) x N_phi]: cos(m phi_p) in row m, sin(m phi_p) in row L + 1 + m
  Eigen::MatrixXd trig_transpose_;  ///< its transpose, for the analysis
};

/// Pbar_lm(x) for l = 0..L, m = 0..l at x = cos theta, s = sin theta >= 0, into out[l (l + 1)/2 + m].
void normalized_legendre(int L, double x, double s, double* out);

}  // namespace bendcap::threed
