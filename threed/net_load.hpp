#pragma once
// The net force and torque of a node field of tractions over the curved surface, and a correction
// that gives a field back the ones it had (used by discretization.load_smoothing).
//
// A free membrane exerts no net force or torque on the fluid: the exact traction jump (3.9),
// Delta f = -(P . grad) . (tau + q n), is the surface divergence of a tensor over a closed surface,
// so its integral vanishes, and with q from the moment balance (3.10) so does that of x x Delta f.
// The node-wise derivatives keep both small but not zero; neighbour averaging (load_smoothing.hpp)
// does not keep them at all (measured: a level-3 figure-7 state, the torque 1.8e-3 of
// int |x| |Delta f| dS before one sweep, 1.5e-2 after).

#include <Eigen/Core>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// The moments of the shape functions over the surface, by which a node field f [3 x n]
/// interpolated over the elements has net force sum_i weight_i f_i and torque
/// sum_i (first_i - weight_i centre) x f_i about the area centroid `centre`.
struct LoadMoments {
  Eigen::VectorXd weight;   ///< [n] integral of the node's shape function over the surface
  Eigen::Matrix3Xd first;   ///< [3 x n] integral of the node's shape function times x
  Eigen::Vector3d centre;   ///< sum first / sum weight: the area centroid
};

/// Net force and torque (about LoadMoments::centre) of a traction field.
struct NetLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// The moments of the mesh with node positions `nodes` [3 x n], by an element rule of degree 5.
LoadMoments load_moments(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes);

/// The net force and torque of f [3 x n].
NetLoad net_load(const LoadMoments& moments, const Eigen::Matrix3Xd& f);

/// Adds to f [3 x n] the field c + omega x (x_i - centre), at the nodes `nodes` [3 x n], whose
/// (c, omega) make the net load of f equal to `target`: the rigid-motion-shaped field of least
/// degree that restores both.
void restore_net_load(const LoadMoments& moments, const Eigen::Matrix3Xd& nodes, const NetLoad& target,
                      Eigen::Matrix3Xd& f);

}  // namespace bendcap::threed
