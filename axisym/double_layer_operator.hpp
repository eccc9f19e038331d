#pragma once
// The double-layer operator A of eq. (2.2) on the meridian for one state (axisym/boundary_integral.hpp
// builds it), kept in the two factors of its quadrature instead of as one matrix:
//   A u = Near u + Far [E_even u_x; E_odd u_sigma],
// Near [2n x 2n] the near elements' fine points (already multiplied by their interpolation) and the
// translation identity's diagonal, Far [2n x 2P] the kernel weights of the P coarse points (zero on
// each target's near elements), E the spectral interpolation of the node values to the coarse points.
// Forming A = Near + Far E would cost 4 P n^2 multiply-adds (P = 6 n: 24 n^3, the largest part of a
// lambda != 1 evaluation, more than the LU of A); an application costs 2 n (2n + 2P) + 2 P n, so the
// handful of GMRES iterations that solve (I - cA) u = b costs a fraction of forming A at every size.

#include <Eigen/Core>

namespace bendcap::axisym {

class DoubleLayerOperator {
 public:
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// @param near_far [2n x (2n + 2P)]: [Near | Far]; even, odd [P x n] (the BoundaryIntegral's,
  /// which must outlive the operator).
  DoubleLayerOperator(RowMajorMatrix near_far, const Eigen::MatrixXd& even, const Eigen::MatrixXd& odd);

  /// 2n: the length of [u_x; u_sigma] at the n markers.
  Eigen::Index size() const { return near_far_.rows(); }
  /// A u: the interpolation to the coarse points, then one product over [u; E u], both in fixed
  /// blocks of rows in one OpenMP region (the bits do not depend on the thread count).
  Eigen::VectorXd operator()(const Eigen::VectorXd& u) const;
  /// A as one matrix (for tests).
  Eigen::MatrixXd dense() const;

 private:
  RowMajorMatrix near_far_;
  const Eigen::MatrixXd* even_;
  const Eigen::MatrixXd* odd_;
};

}  // namespace bendcap::axisym
