#pragma once
// The real spherical harmonics of threed/spherical_harmonics.hpp at a node set that the three
// coordinate-plane reflections map onto itself (the subdivided octahedron's unit-sphere nodes),
// stored at one node of each orbit: the products with the basis, and its least-squares fit, cost an
// eighth of the dense ones in work and memory.
//
// A reflection sigma (bit a set: coordinate a negated) maps each harmonic onto plus or minus
// itself, Y_k(sigma s) = chi_p(sigma) Y_k(s), chi_p(sigma) = (-1)^popcount(p & sigma), with the
// parity class p(k) of Y_lm (pole on z, phi from x; m < 0 the sin(|m| phi) harmonics):
//   x -> -x (phi -> pi - phi): odd when |m| is odd for the cos harmonics, even for the sin ones;
//   y -> -y (phi -> -phi):     odd for the sin harmonics;
//   z -> -z (theta -> pi - theta): odd when l + |m| is odd (Pbar_lm(-x) = (-1)^(l+m) Pbar_lm(x)).
// A node s_i = sigma_i s_r of orbit r (s_r: all coordinates >= 0) then gives
//   (B^T X)_k = sum_r Y_k(s_r) Z_{r,p(k)},   Z_{r,p} = sum_{i in r} chi_p(sigma_i) X_i,
//   (B C)_i   = sum_p chi_p(sigma_i) sum_{k in p} Y_k(s_r) C_k,
// and B^T B is block diagonal over the eight classes, block p = sum_r |r| Y_k(s_r) Y_k'(s_r)
// (two classes' harmonics are orthogonal over every orbit). An orbit on a coordinate plane has
// fewer than eight nodes; a class odd under a reflection that fixes it vanishes there (stored as 0).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <vector>

#include "threed/spherical_harmonics.hpp"

namespace bendcap::threed {

class OctantBasis {
 public:
  /// The harmonics of `harmonics` at the unit vectors `labels` [3 x n]. std::invalid_argument when
  /// the labels are not mapped onto themselves, bit for bit, by the three reflections, or do not
  /// determine the series by least squares.
  OctantBasis(const SphericalHarmonics& harmonics, const Eigen::Matrix3Xd& labels);

  int node_count() const { return static_cast<int>(orbit_.size()); }
  /// Coefficients of the series, (L + 1)^2, in the order of SphericalHarmonics::index.
  int size() const { return static_cast<int>(class_order_.size()); }
  int orbit_count() const { return static_cast<int>(reduced_.rows()); }

  /// The parity class of harmonic (l, m): bits 0, 1, 2 set where it is odd under x, y, z -> -x, -y, -z.
  static int parity_class(int l, int m);

  /// The least-squares coefficients [size x k] of the series through node values X [n x k]:
  /// (B^T B)^-1 B^T X.
  Eigen::MatrixXd fit(const Eigen::MatrixXd& X) const;
  /// B C [n x k]: the series of coefficients C [size x k] at the nodes.
  Eigen::MatrixXd times(const Eigen::MatrixXd& C) const;

 private:
  /// Z [orbits x k] of class p, from node values [n x k].
  Eigen::MatrixXd orbit_sums(const Eigen::MatrixXd& X, int p) const;
  /// B^T X for node values X [n x k]: R_p^T Z_p for every class, rows in class order [size x k].
  Eigen::MatrixXd reduced_transpose_times(const Eigen::MatrixXd& X) const;
  /// Rows in class order to rows in harmonic order.
  Eigen::MatrixXd in_harmonic_order(const Eigen::MatrixXd& by_class) const;

  std::vector<int> orbit_;           ///< per node: its orbit
  std::vector<unsigned char> sign_;  ///< per node: the reflection sigma_i from its orbit's s_r
  std::vector<int> class_order_;     ///< column j of reduced_ holds harmonic class_order_[j]
  std::array<int, 9> class_begin_{};  ///< class p in columns [class_begin_[p], class_begin_[p + 1])
  Eigen::MatrixXd reduced_;          ///< [orbits x size]: Y_k(s_r), columns by class
  std::array<Eigen::LLT<Eigen::MatrixXd>, 8> gram_;  ///< block p of B^T B, factored
};

}  // namespace bendcap::threed
