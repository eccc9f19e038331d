#pragma once
// The tank-treading frequency of a stationary shape from the motion of its z = 0 trace between two
// nearby times (section 6.1 of [Pozrikidis2001]: the reduced frequency f = 4 pi / (k T)).
//
// At a stationary shape in simple shear the material points of the z = 0 trace circulate along the
// trace itself (they stay on the plane by the symmetry z -> -z). A point at polar angle theta about
// the centre turns at omega(theta) = dtheta/dt, so one revolution takes T = int_0^{2 pi} dtheta /
// |omega(theta)| wherever the point starts. Sampled at the material points: omega_i = dtheta_i / dt
// over the interval (the rate at its mid-time to O(dt^2)), placed at the mid-interval angle, and
// the periodic trapezoidal rule over the samples sorted by angle. Unlike timing a half revolution
// of one point, this needs the shape to be stationary only over the interval.

#include <Eigen/Core>

namespace bendcap::threed {

/// 4 pi / (rate T) from the (x, y) positions [2 x m] of the same m material points at two times
/// dt > 0 apart, angles about `centre`. Returns 0 when no revolution is defined: fewer than 3
/// points, or points that do not all turn the same way (one at rest, or turning back).
double orbit_frequency(const Eigen::Matrix2Xd& before, const Eigen::Matrix2Xd& after, double dt,
                       const Eigen::Vector2d& centre, double rate);

}  // namespace bendcap::threed
