#pragma once
// Neighbour smoothing of the traction jump (discretization.load_smoothing sweeps,
// docs/bending_stability.md, "Smoothing the load").
//
// The node-wise derivatives of (3.7), (5.1) and (3.9) let mesh-scale modes grow in shear flow with
// material node motion: at level 3 they end the stiffest runs of figure 3 (G = 0.2, kappa_hat =
// 0.15 at kt = 4.08), at level 4 even runs without bending. Sweeps of neighbour averaging of
// Delta f before the boundary integral,
//     Delta f_i <- Delta f_i + alpha (mean over j in N(i) of Delta f_j - Delta f_i),
// N(i) the nodes sharing an element with node i, with alpha = kLoadSmoothingWeight = 0.5 (it damps
// the mesh-scale part most; above 0.5 a sweep overshoots and flips it), change a smooth load by
// O(sweeps h^2 Delta_s Delta f), the paper's scheme as h -> 0. The smoothing length grows as
// sqrt(sweeps) h, so 4^(level - 3) sweeps smooth over the same length at every level. The sweeps
// do not keep the net force and torque of the load; the solver gives them back afterwards
// (restore_net_load, threed/net_load.hpp).

#include <Eigen/Core>
#include <vector>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// The weight alpha of a sweep in the solver (discretization.load_smoothing).
constexpr double kLoadSmoothingWeight = 0.5;

/// For each node, the other nodes of the elements that share it, ascending.
std::vector<std::vector<int>> element_neighbours(const TriangleMesh& mesh);

/// One sweep of neighbour averaging with weight alpha of a node field f [m x n_nodes].
Eigen::MatrixXd smooth_over_neighbours(const std::vector<std::vector<int>>& neighbours, double alpha,
                                       const Eigen::MatrixXd& f);

}  // namespace bendcap::threed
