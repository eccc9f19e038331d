#pragma once
// The Laplace-Beltrami operator of nodal fields on the six-node mesh, in the weak form of linear
// elements: every six-node element is split into the four flat triangles of its vertex and
// mid-edge nodes, on which the stiffness matrix of the linear shape functions is the cotangent
// formula, and the mass matrix is lumped onto the nodes with the Voronoi areas A_i of Meyer,
// Desbrun, Schroeder & Barr (2003, "Discrete differential-geometry operators for triangulated
// 2-manifolds"; the part of each triangle nearer to a corner than to the others):
//   (Delta_s f)_i = (1 / A_i) sum_j (cot alpha_ij + cot beta_ij) / 2 (f_j - f_i),
// alpha_ij, beta_ij the angles opposite the edge ij in its two triangles. The cotangent matrix
// is symmetric negative semidefinite and the A_i are positive (NaN results where a node's is not),
// so the operator has real
// eigenvalues <= 0: applied twice (a fourth-order bending operator) it damps every mesh mode,
// which repeated node-wise differentiation does not guarantee. Vertex and mid-edge nodes are
// treated alike. (The Galerkin operator of the quadratic elements themselves, M^{-1} S with the
// consistent mass matrix M, has the same symmetry but is a poor approximation at the vertices,
// where the shape functions integrate to zero: docs/bending_stability.md.)

#include <Eigen/Core>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// Delta_s f at the nodes [m x n_nodes] of the nodal fields f [m x n_nodes] (one field per row)
/// on the mesh with node positions `nodes` [3 x n_nodes]; NaN where a flat triangle is degenerate
/// or a Voronoi area is not positive (a folded or badly distorted mesh).
Eigen::MatrixXd laplace_beltrami(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const Eigen::MatrixXd& fields);

}  // namespace bendcap::threed
