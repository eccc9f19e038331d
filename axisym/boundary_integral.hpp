#pragma once
// The boundary integrals of eq. (2.2) of [Pozrikidis2001] on the meridian, collocated at the
// markers, with the ring kernels of axisym/ring_kernels.hpp:
//   single layer  S_i = int M(x_i, x) Delta f(x) dl(x),
//   double layer  (A u)_i = PV int D(x_i, x) u(x) dl(x)
//                        = int D_{a x} (u_x - u_x(x_i)) dl - 4 pi delta_{a x} u_x(x_i) + int D_{a s} u_s dl,
// the x-column by the rigid-motion identity PV int T_jik n_k dS = -4 pi delta_ij for a translation
// along the axis (Pozrikidis 1992, section 4). A uniform radial field is not a rigid motion, so the
// sigma-column has no such identity; its kernel is bounded at the target and is integrated as is.
//
// Quadrature, per target marker i and element e:
//  * far elements: Gauss-Legendre on the whole element;
//  * near elements (closer to x_i than their own length): the element split into 4 parts;
//  * the two elements holding x_i: split into 4 parts; for the single layer off the axis, the log
//    singularity kRingLogCoefficient ln|theta - theta_i| of M is subtracted and integrated by the
//    -ln(t)-weighted Gauss rule (on the axis M is bounded and needs no subtraction).
// Vectors of node values are stacked [x-components of markers 0..N; sigma-components 0..N].

#include <Eigen/Core>

#include "axisym/double_layer_operator.hpp"
#include "axisym/meridian_quadrature.hpp"
#include "axisym/parameters.hpp"

namespace bendcap::axisym {

class BoundaryIntegral {
 public:
  /// `elliptic`: how the ring kernels evaluate K and E (axisym/ring_kernels.hpp).
  BoundaryIntegral(const MeridianBasis& basis, int points_per_element, EllipticIntegrals elliptic);

  /// S at every marker [2(N+1)] for the traction jump given at the markers.
  Eigen::VectorXd single_layer(const Eigen::VectorXd& x, const Eigen::VectorXd& sigma,
                               const Eigen::VectorXd& df_x, const Eigen::VectorXd& df_sigma) const;

  /// The double-layer operator A [2(N+1) x 2(N+1)] acting on marker velocities, in factors
  /// (axisym/double_layer_operator.hpp); it refers to this BoundaryIntegral, which must outlive it.
  DoubleLayerOperator double_layer(const Eigen::VectorXd& x, const Eigen::VectorXd& sigma) const;

 private:
  enum class Treatment { far, near, holds_target };
  Treatment treatment(int target, int element, const Eigen::VectorXd& x, const Eigen::VectorXd& sigma) const;

  int intervals_;  // meridian elements from pole to pole
  double element_angle_;
  EllipticIntegrals elliptic_;
  PointSet coarse_, fine_, log_start_, log_end_;
};

}  // namespace bendcap::axisym
