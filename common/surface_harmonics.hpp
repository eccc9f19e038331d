#pragma once
// Real surface harmonics about the x axis, the axis of symmetry of both solvers, through
// Boost.Math's associated Legendre functions. With theta the polar angle from +x and phi the
// azimuth about x, measured from +y toward +z (the angles of common/reference_shapes.hpp):
//   Y_l0 = P_l(cos theta),
//   Y_lm = c_lm P_l^m(cos theta) cos(m phi),  Y_l,-m = c_lm P_l^m(cos theta) sin(m phi)  (m = 1..l),
//   c_lm = sqrt(2 (l - m)! / (l + m)!), P_l^m without the Condon-Shortley phase.
// These are Schmidt semi-normalised: every Y_lm has the mean square 1/(2l + 1) of the zonal P_l
// over the sphere, |Y_lm| <= 1, and int Y_lm Y_l'm' dOmega = 4 pi/(2l + 1) delta_ll' delta_mm'.
// A shape mode of amplitude epsilon, r = R (1 + epsilon Y_lm), is then the same bump in both
// solvers (m = 0) and in every orientation m.

#include <Eigen/Core>
#include <vector>

namespace bendcap {

/// Y_lm(theta, phi) as above; 0 <= |m| <= l.
double surface_harmonic(int l, int m, double theta, double phi);

/// Every Y_lm with l <= max_degree at once, at index l^2 + l + m, by the Legendre recurrence in l
/// for each m (Boost's legendre_next); the normalisation factors are computed once, at
/// construction, for evaluation at many directions.
class SurfaceHarmonicSet {
 public:
  explicit SurfaceHarmonicSet(int max_degree);
  int max_degree() const { return max_degree_; }
  /// (max_degree + 1)^2.
  int size() const { return static_cast<int>(factor_.size()); }
  /// The values at `direction` (any length > 0) into `values` [size()].
  void evaluate(const Eigen::Vector3d& direction, Eigen::Ref<Eigen::VectorXd> values) const;

 private:
  int max_degree_;
  std::vector<double> factor_;  // c_lm times the sign that undoes the Condon-Shortley phase, at l^2 + l + m
};

}  // namespace bendcap
