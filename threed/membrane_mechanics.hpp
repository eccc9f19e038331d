#pragma once
// Membrane mechanics on the 3D mesh, at the nodes (section 5 of [Pozrikidis2001]):
//  * node normals: element normals at the node averaged over the elements sharing it;
//  * the Cartesian curvature tensor B = P . grad n from (3.7), solved at each node of each
//    element with n and x varying quadratically over the element, averaged over the elements
//    sharing the node and replaced by its symmetric (tangential) part;
//  * mean curvature 2 kappa_m = tr B (3.6); bending moments m (4.6); the transverse shear q (3.10):
//    nodal operator, q = tr(J) . P from the moment gradient J = (P . grad) m (5.1), averaged;
//    weak operator, q = kappa_B grad_s (2 kappa_m) (the same for the law (4.6), by Codazzi's identity);
//  * the surface deformation gradient F^S against the reference shape (4.1), V^2 = F^S F^S^T (4.2),
//    and the in-plane tensions tau = a P + b V^2 (4.3) from the shared membrane laws;
//  * the traction jump Delta f = -(P . grad) . (tau + q n) (3.9): nodal operator, by the same nodal
//    surface gradient (as the paper); weak operator, as -(P . grad) . tau - (div_s q) n - B . q with
//    div_s q = kappa_B Delta_s (2 kappa_m) by the weak Laplace-Beltrami operator of
//    threed/surface_laplacian.hpp (docs/bending_stability.md compares the two).
// Every surface gradient uses one rule: at local node l of element e, with the tangents x_xi,
// x_eta of the quadratic element and the node normal n, grad f = M^{-1} [f_xi; f_eta; 0] with
// M = [x_xi; x_eta; n] (rows), which is (3.7)/(5.1) for any field f.

#include <Eigen/Core>
#include <vector>

#include "common/bending_laws.hpp"
#include "common/membrane_laws.hpp"
#include "threed/mesh.hpp"
#include "threed/parameters.hpp"

namespace bendcap::threed {

/// The local frames of a mesh state at every local node of every element, stored node by node:
/// slot first[i] + j belongs to node i and its j-th element (e, l) = mesh.node_elements[i][j].
struct NodalFrames {
  Eigen::Matrix3Xd normals;  ///< [3 x n_nodes] averaged unit node normals n
  std::vector<int> first;    ///< [n_nodes + 1] node i's slots are [first[i], first[i + 1])
  /// Per slot: [x_xi x_eta n_e] (columns), element e's tangents and its own unit normal at node i.
  std::vector<Eigen::Matrix3d> element;
  std::vector<Eigen::Matrix3d> inverse;  ///< per slot: M^{-1}, M = [x_xi; x_eta; n] (rows), n the node normal
};

NodalFrames nodal_frames(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes);

/// The reference configuration of the elastic tensions: per element and local node the inverse
/// of [X_xi X_eta n^R] (columns, n^R the element's unit normal there), so that
/// F^S = [x_xi x_eta 0] times it (4.1).
struct MembraneReference {
  std::vector<std::array<Eigen::Matrix3d, 6>> inverse_frame;
  double kappa_m = 0.0;  ///< reference mean curvature of the bending law (4.6)
};

MembraneReference membrane_reference(const TriangleMesh& mesh, const Eigen::Matrix3Xd& reference_nodes,
                                     double kappa_m_reference);

/// Everything the force balance produces at the nodes.
struct MembraneLoads {
  Eigen::Matrix3Xd normals;               ///< averaged unit normals
  std::vector<Eigen::Matrix3d> B;         ///< curvature tensor (symmetric, tangential)
  Eigen::VectorXd kappa_m;                ///< mean curvature
  std::vector<Eigen::Matrix3d> m;         ///< bending moments (4.6)
  Eigen::Matrix3Xd q;                     ///< transverse shear tension (3.10)
  std::vector<Eigen::Matrix3d> tau;       ///< in-plane tensions (4.3), averaged over elements
  Eigen::Matrix2Xd principal_tensions;    ///< eigenvalues of tau in the tangent plane (larger first)
  Eigen::Matrix3Xd df;                    ///< traction jump (3.9)
};

/// The eigenvalues of sym(tau) whose eigenvectors lie in the tangent plane of normal n, larger first.
Eigen::Vector2d principal_tensions(const Eigen::Matrix3d& tau, const Eigen::Vector3d& n);

MembraneLoads membrane_loads(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const MembraneReference& ref,
                             const MembraneLaw& membrane, const BendingLaw& bending,
                             BendingOperator op = BendingOperator::nodal);

/// The element-averaged traction jump of eqs. (5.3)-(5.4) [3 x n_elements]:
///   mean Delta f = -(1/S_E) closed-int [b . tau + (b . q) n] dl,  b = t x n,
/// along the three curved edges of each element (Gauss-Legendre per edge, tau, q and n interpolated
/// quadratically from the nodes), S_E the element area. By the surface divergence theorem (3.8)
/// this is the element mean of (3.9) without differentiating tau and q once more.
Eigen::Matrix3Xd element_mean_traction(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const MembraneLoads& loads);

}  // namespace bendcap::threed
