#pragma once
// The linearised normal dynamics of a 3D capsule about an equilibrium state (the stability
// diagnosis of docs/bending_stability.md): perturbing node j along its normal by h and taking the
// normal velocity at node i gives the Jacobian J_ij = n_i . du_i / dh_j.

#include <Eigen/Core>

#include "threed/capsule_model.hpp"

namespace bendcap::threed {

/// J [n x n] about the model's initial state, by one-sided differences of step h. The difference
/// error is h times the second derivative of the velocity, which the stiffness of bending makes
/// large: at h = 1e-6 it alone puts eigenvalues of the neutral modes at +1.4e-3 (level 3, spectral
/// operator), falling in proportion to h (+1.4e-5 at h = 1e-8); the rounding error, ~1e-16 / h
/// relative, stays far below that at h = 1e-8.
Eigen::MatrixXd normal_jacobian(const CapsuleModel& model, double h = 1e-8);

/// The full Jacobian [3n x 3n] of the node velocities in the node positions (state layout,
/// node-major), by one-sided differences of step h: what the tangential modes of an elastic
/// membrane need.
Eigen::MatrixXd velocity_jacobian(const CapsuleModel& model, double h = 1e-8);

/// The zonal harmonic P_l(z) of degree l = 2, 3 or 4 about z at the unit vectors `normals`
/// [3 x n] (unnormalised): a linear bending mode of the sphere.
Eigen::VectorXd zonal_harmonic(const Eigen::Matrix3Xd& normals, int l);

}  // namespace bendcap::threed
