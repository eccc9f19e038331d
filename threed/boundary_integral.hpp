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
//  * e holds node i (singular): polar_triangle_rule centred on the node's local coordinates, in
//    the element's metric there (so that the polar radius is the distance to first order), over
//    the one sub-triangle opposite a vertex node or the two that meet at a mid-edge node. The
//    polar Jacobian rho cancels the 1/r of G; on the smooth element K = O(1/r) as well
//    (d . n = O(r^2)), so the same points integrate the double layer directly;
//  * x_i is within twice the element's size (near-singular): the element is split into four,
//    recursively, until x_i is at least twice each piece's size away; the triangle rule of the
//    constructor on each piece. A fixed rule on near elements would leave errors falling only like
//    h (their share of the integral is O(h), integrated to a fixed relative error);
//  * otherwise (regular): the triangle rule of the constructor on the whole element.

#include <Eigen/Core>
#include <vector>

#include "threed/mesh.hpp"
#include "threed/surface_geometry.hpp"
#include "threed/triangle_quadrature.hpp"

namespace bendcap::threed {

class BoundaryIntegral {
 public:
  /// @param mesh            connectivity (node positions of any state are ignored)
  /// @param regular_order   polynomial degree of the triangle rule on regular elements and pieces
  /// @param singular_points Gauss points per polar direction and angular panel on singular elements
  explicit BoundaryIntegral(const TriangleMesh& mesh, int regular_order = 5, int singular_points = 8);

  /// S_i = int G(x_i, x) f(x) dS(x) at every node [3 x n].
  /// @param nodes   [3 x n] node positions
  /// @param density [3 x n] f at the nodes
  Eigen::Matrix3Xd single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density) const;
  /// The same at the target nodes listed only [3 x targets.size()] (reflection symmetry).
  Eigen::Matrix3Xd single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density,
                                const std::vector<int>& targets) const;

  /// The double-layer operator A [3n x 3n], node-major (row 3 i + a, column 3 j + b).
  /// @param nodes [3 x n] node positions
  Eigen::MatrixXd double_layer_matrix(const Eigen::Matrix3Xd& nodes) const;
  /// The rows of the listed target nodes only [3 targets.size() x 3n] (row 3 t + a for targets[t]).
  Eigen::MatrixXd double_layer_matrix(const Eigen::Matrix3Xd& nodes, const std::vector<int>& targets) const;

  /// (A u)_i at every node [3 x n] for u [3 x n] given at the nodes: the matrix's rows applied
  /// without storing them (same points, same sums; O(n) memory instead of 9 n^2 doubles).
  Eigen::Matrix3Xd double_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& u) const;

  /// PV int K(x_i, x) dS(x) computed directly by the quadrature above, [3 x 3n], block i in
  /// columns 3i..3i+2; -4 pi I on a closed smooth surface, up to discretization error.
  Eigen::Matrix3Xd stresslet_principal_value(const Eigen::Matrix3Xd& nodes) const;

 private:
  std::vector<int> all_nodes() const;
  /// Calls visit(e, N, x, n, w) for every quadrature point of every element for target node i
  /// (the treatments above): N [1 x 6] the shape-function values, x the point, n the unit normal,
  /// w the weight times the area element. `regular` holds the geometry at the regular rule's points.
  template <class Visit>
  void for_each_source_point(int i, const Eigen::Matrix3Xd& nodes, const SurfaceSamples& regular,
                             Visit&& visit) const;

  TriangleMesh mesh_;
  TriangleRule regular_rule_;
  std::vector<Eigen::Matrix<double, 1, 6>> regular_values_;  // shape functions at the regular rule's points
  int singular_points_;
};

}  // namespace bendcap::threed
