#pragma once
// Spectral representation of functions along the meridian.
//
// Markers sit at the fixed Lagrangian angles theta_j = j pi / N, j = 0..N, from the pole of
// smallest x (theta = 0) to the other pole (theta = pi). Reflected through a pole, the meridian
// continues smoothly into the other half-plane: x(theta) and every scalar (curvatures, tensions,
// moments, the normal traction) are even functions of theta, sigma(theta) and every tangential
// scalar (q, the tangential traction) are odd. Even functions are cosine series, odd functions
// sine series:
//   even: f(theta) = sum_{k=0}^{N} c_k a_k cos(k theta),  c_0 = c_N = 1/2, else 1 (DCT-I);
//   odd:  f(theta) = sum_{k=1}^{N-1} b_k sin(k theta)                       (DST-I).
// The parity builds the pole symmetry conditions into the representation, and derivatives are
// spectrally accurate. An exponential filter exp(-alpha (k/N)^16) may damp the highest modes
// (alpha = 0: no filter; alpha = 36 damps mode N to machine precision).

#include <Eigen/Core>
#include <vector>

namespace bendcap::axisym {

enum class Parity { even, odd };

class MeridianBasis {
 public:
  /// N intervals between N+1 markers; filter strength alpha >= 0.
  MeridianBasis(int intervals, double filter_alpha);

  int intervals() const { return intervals_; }
  int nodes() const { return intervals_ + 1; }
  /// Marker angle theta_j.
  double theta(int j) const;

  /// Matrix [thetas.size() x (N+1)] mapping node values of a function of the given parity to its
  /// derivative of order `derivative` (0, 1 or 2) at the angles `thetas`. Node values of odd
  /// functions at the poles are ignored (they vanish).
  Eigen::MatrixXd evaluation(Parity parity, const std::vector<double>& thetas, int derivative) const;

  /// Same at the marker angles themselves: [(N+1) x (N+1)].
  Eigen::MatrixXd node_derivative(Parity parity, int derivative) const;

  /// Series coefficients (a_k or b_k, filtered) of node values.
  Eigen::VectorXd coefficients(Parity parity, const Eigen::VectorXd& values) const;
  /// Value of the series with the given coefficients at theta.
  double evaluate(Parity parity, const Eigen::VectorXd& coefficients, double theta) const;

 private:
  // Basis function k (cos or sin, with the DCT weight c_k) and its derivatives at theta.
  double mode(Parity parity, int k, double theta, int derivative) const;
  // [(N+1) x (N+1)]: node values -> filtered coefficients.
  Eigen::MatrixXd analysis(Parity parity) const;

  int intervals_;
  Eigen::VectorXd filter_;  // filter factor per mode k = 0..N
  Eigen::MatrixXd analysis_even_, analysis_odd_;
};

}  // namespace bendcap::axisym
