#pragma once
// The shape modes of a closed surface, star-shaped about its volume centroid c: the coefficients
// of r(theta, phi) = |x - c| in the surface harmonics of common/surface_harmonics.hpp,
//   r = r_0 [1 + sum_{l >= 1} sum_m epsilon_lm Y_lm],   r_0 the mean radius (the l = 0 part),
// projected as epsilon_lm = (2l + 1)/(4 pi r_0) int r Y_lm dOmega, with the solid angle
// dOmega = (x - c) . n / |x - c|^3 dS taken from a quadrature of the surface. Both solvers report
// the amplitude of each degree, A_l = sqrt(sum_m epsilon_lm^2), which does not depend on the
// orientation; a shape.kind = "modes" shape of one mode starts with A_l = |amplitude|. In the
// linear regime each A_l of a capsule under bending alone decays at Lamb's rate
// (docs/bending_mode_theory.md).

#include <Eigen/Core>
#include <vector>

namespace bendcap {

/// A quadrature of a closed surface: int g dS ~ sum_q weights(q) g(points.col(q)).
struct SurfaceQuadrature {
  Eigen::Matrix3Xd points;   ///< [3 x Q]
  Eigen::Matrix3Xd normals;  ///< [3 x Q] outward unit normals
  Eigen::VectorXd weights;   ///< [Q] dS weights
};

/// The degrees of the timeseries.csv columns mode_2 .. mode_6 (common/timeseries_columns.hpp).
inline constexpr int kFirstReportedMode = 2, kLastReportedMode = 6;

/// A_l for l = 0 .. max_degree (A_0 = 1); A_1 vanishes to second order about the volume centroid.
std::vector<double> degree_amplitudes(const SurfaceQuadrature& surface, int max_degree);

}  // namespace bendcap
