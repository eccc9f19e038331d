#pragma once
// Imposed (undisturbed) flows u^infinity of eq. (2.2) of [Pozrikidis2001].
//   quiescent: 0;  simple shear: (k y, 0, 0) (section 6);
//   uniaxial extension along x: k (x, -y/2, -z/2);  planar extension: k (x, -y, 0).

#include <Eigen/Core>

#include "common/parameters.hpp"

namespace bendcap {

/// Imposed velocity at a point of space.
Eigen::Vector3d imposed_velocity(const FlowParams& flow, const Eigen::Vector3d& x);

/// Imposed velocity (u_x, u_sigma) at a point (x, sigma) of a meridional plane; only for flows
/// symmetric about the x-axis (quiescent, uniaxial extension), otherwise std::invalid_argument.
Eigen::Vector2d imposed_velocity_axisymmetric(const FlowParams& flow, const Eigen::Vector2d& x);

}  // namespace bendcap
