#pragma once
// The Laplace-Beltrami operator of nodal fields on the curved six-node mesh, in its weak
// (Galerkin) form: with the quadratic shape functions N_i of threed/mesh.hpp on the curved elements,
//   M_ij = int N_i N_j dS (mass),   S_ij = -int grad_s N_i . grad_s N_j dS (stiffness),
//   Delta_s f = M^{-1} S f,
// i.e. the L2 projection onto the quadratic nodal fields of the weak Laplacian of f. S is
// symmetric negative semidefinite and M symmetric positive definite, so M^{-1} S has real
// eigenvalues <= 0: applied twice (a fourth-order bending operator) it damps every mesh mode,
// which repeated node-wise differentiation does not guarantee.

#include <Eigen/Core>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// Delta_s f at the nodes [m x n_nodes] of the nodal fields f [m x n_nodes] (one field per row)
/// on the mesh with node positions `nodes` [3 x n_nodes]; NaN where the mass matrix is singular
/// (a folded mesh).
Eigen::MatrixXd laplace_beltrami(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const Eigen::MatrixXd& fields);

}  // namespace bendcap::threed
