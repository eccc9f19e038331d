#pragma once
// The boundary integrals of eq. (2.2) of [Pozrikidis2001] on the six-node curved triangles of
// threed/mesh.hpp, collocated at the nodes, with the kernels of common/stokes_green.hpp
// (d = x - x_i, outward normal):
//   single layer  S_i = int G(x_i, x) . f(x) dS(x),
//   double layer  (A u)_i = PV int u_j(x) T_jik(x, x_i) n_k(x) dS(x)
//                         = int (u(x) - u(x_i)) . K(x) dS(x) - 4 pi u(x_i),   K_ij = T_ijk n_k,
// the second form by the rigid-motion identity PV int T_ijk n_k dS = -4 pi delta_ij for x_i on a
// closed surface (Pozrikidis 1992, section 4). Densities f and u are given at the nodes and vary
// quadratically over each element, with the shape functions of the position.
//
// Quadrature, per target node i and element e, always on the curved element:
//  * e holds node i (singular): polar coordinates (rho, theta) in the (xi, eta) plane centred on
//    the node, over the one sub-triangle opposite a vertex node or the two sub-triangles that meet
//    at a mid-edge node; Gauss points in theta per sub-triangle and in rho / rho_edge(theta). The
//    polar Jacobian rho cancels the 1/r of G; on the smooth element K = O(1/r) as well
//    (d . n = O(r^2)), so the same points integrate the double layer directly;
//  * e has a node closer to x_i than the element's longest edge (near-singular): the same polar
//    rule centred on that nearest node, which clusters points where the kernel peaks. Without it
//    the errors of the identities fall only like h (the near elements' share of the integral is
//    O(h), integrated to a fixed relative error) instead of about h^4;
//  * otherwise: the triangle rule of the constructor.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "threed/mesh.hpp"
#include "threed/surface_geometry.hpp"
#include "threed/triangle_quadrature.hpp"

namespace bendcap::threed {

class BoundaryIntegral {
 public:
  /// @param mesh            connectivity (node positions of any state are ignored)
  /// @param regular_order   polynomial degree of the triangle rule on elements not holding the target
  /// @param singular_points Gauss points per polar direction and sub-triangle on elements holding it
  explicit BoundaryIntegral(const TriangleMesh& mesh, int regular_order = 5, int singular_points = 8);

  /// S_i = int G(x_i, x) f(x) dS(x) at every node [3 x n].
  /// @param nodes   [3 x n] node positions
  /// @param density [3 x n] f at the nodes
  Eigen::Matrix3Xd single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density) const;

  /// The double-layer operator A [3n x 3n], node-major (row 3 i + a, column 3 j + b).
  /// @param nodes [3 x n] node positions
  Eigen::MatrixXd double_layer_matrix(const Eigen::Matrix3Xd& nodes) const;

  /// (A u)_i at every node [3 x n], for u [3 x n] given at the nodes.
  Eigen::Matrix3Xd double_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& u) const;

  /// PV int K(x_i, x) dS(x) computed directly by the quadrature above, [3 x 3n], block i in
  /// columns 3i..3i+2; -4 pi I on a closed smooth surface, up to discretization error.
  Eigen::Matrix3Xd stresslet_principal_value(const Eigen::Matrix3Xd& nodes) const;

 private:
  /// The polar rule centred on one local node: weights (polar Jacobian included) and the shape
  /// functions at the points (rows: N, dN/dxi, dN/deta).
  struct PolarRule {
    std::vector<double> weight;
    std::vector<Eigen::Matrix<double, 3, 6>> shape;
  };
  static PolarRule polar_rule(int local_node, int points);

  /// Calls visit(e, N, x, n, w) for every quadrature point of every element for target node i
  /// (the treatments above); `regular` holds the geometry at the regular rule's points:
  /// N [1 x 6] the shape-function values, x the point, n the unit normal, w weight times area element.
  template <class Visit>
  void for_each_source_point(int i, const Eigen::Matrix3Xd& nodes, const SurfaceSamples& regular,
                             Visit&& visit) const;

  TriangleMesh mesh_;
  TriangleRule regular_rule_;
  std::vector<Eigen::Matrix<double, 1, 6>> regular_values_;  // shape functions at the regular rule's points
  std::array<PolarRule, 6> polar_;                           // centred on local node k = 0..5
};

}  // namespace bendcap::threed
