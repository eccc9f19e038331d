#pragma once
// Neighbour smoothing of the traction jump (discretization.load_smoothing, docs/bending_stability.md,
// "Smoothing the load").
//
// The node-wise derivatives of (3.7), (5.1) and (3.9) let mesh-scale modes grow in shear flow with
// material node motion: at level 3 they end the stiffest runs of figure 3 (G = 0.2, kappa_hat =
// 0.15 at kt = 4.08), at level 4 even runs without bending. One sweep of neighbour averaging of
// Delta f before the boundary integral,
//     Delta f_i <- Delta f_i + alpha (mean over j in N(i) of Delta f_j - Delta f_i),
// N(i) the nodes sharing an element with node i, removes the load's mesh-scale part (alpha = 0.5
// damps it most; above 0.5 the sweep overshoots and flips it) and changes a smooth load by
// O(alpha h^2 Delta_s Delta f): consistent at second order, the paper's scheme as alpha -> 0.

#include <Eigen/Core>
#include <vector>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// For each node, the other nodes of the elements that share it, ascending.
std::vector<std::vector<int>> element_neighbours(const TriangleMesh& mesh);

/// One sweep of neighbour averaging with weight alpha of a node field f [m x n_nodes].
Eigen::MatrixXd smooth_over_neighbours(const std::vector<std::vector<int>>& neighbours, double alpha,
                                       const Eigen::MatrixXd& f);

}  // namespace bendcap::threed
