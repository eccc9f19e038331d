#include "common/shape_modes.hpp"

#include <cmath>
#include <numbers>

#include "common/surface_harmonics.hpp"

namespace bendcap {

std::vector<double> degree_amplitudes(const SurfaceQuadrature& s, int max_degree) {
  // The volume and the volume centroid by the divergence theorem:
  // V = (1/3) int x . n dS, V c_i = (1/2) int x_i^2 n_i dS.
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (Eigen::Index q = 0; q < s.points.cols(); ++q) {
    const Eigen::Vector3d x = s.points.col(q), n = s.normals.col(q);
    volume += s.weights(q) * x.dot(n) / 3.0;
    moment += s.weights(q) * 0.5 * x.cwiseProduct(x).cwiseProduct(n);
  }
  const Eigen::Vector3d centre = moment / volume;
  const SurfaceHarmonicSet harmonics(max_degree);
  Eigen::VectorXd integrals = Eigen::VectorXd::Zero(harmonics.size());  // int r Y_lm dOmega
  Eigen::VectorXd Y(harmonics.size());
  for (Eigen::Index q = 0; q < s.points.cols(); ++q) {
    const Eigen::Vector3d d = s.points.col(q) - centre;
    const double r = d.norm();
    const double solid_angle = s.weights(q) * d.dot(s.normals.col(q)) / (r * r * r);
    harmonics.evaluate(d, Y);
    integrals += (r * solid_angle) * Y;
  }
  const double mean_radius = integrals(0) / (4.0 * std::numbers::pi);
  std::vector<double> amplitudes(static_cast<std::size_t>(max_degree) + 1, 0.0);
  for (int l = 0; l <= max_degree; ++l) {
    double sum = 0.0;
    for (int m = -l; m <= l; ++m) {
      const double epsilon = (2 * l + 1) * integrals(l * l + l + m) / (4.0 * std::numbers::pi * mean_radius);
      sum += epsilon * epsilon;
    }
    amplitudes[static_cast<std::size_t>(l)] = std::sqrt(sum);
  }
  return amplitudes;
}

}  // namespace bendcap
