#pragma once
// Reference (initial) capsule shapes: sphere, spheroid with any semi-axes, the biconcave disk of
// eq. (5.5) of [Pozrikidis2001], and a sphere with surface harmonics added (kind "modes":
// r = R [1 + sum epsilon_lm Y_lm], common/surface_harmonics.hpp), each scaled to a given
// equivalent-volume radius a_eq.
// The axis of symmetry is x. Shapes are parametrised by a polar-like angle theta in [0, pi]
// (theta = 0 at the pole of smallest x) and an azimuth phi:
//   meridian(theta) = (x, sigma), sigma >= 0, for the axisymmetric solver;
//   surface(theta, phi) = (x, sigma_y cos phi, sigma_z sin phi) for the 3D mesher.
// x(theta) is even and sigma(theta) odd about both poles, so the meridian extends smoothly
// through the poles (what a spectral meridian representation needs).

#include <Eigen/Core>
#include <vector>

#include "common/parameters.hpp"

namespace bendcap {

class ReferenceShape {
 public:
  /// The shape described by the [shape] section (rotation is not applied here).
  explicit ReferenceShape(const ShapeParams& params);

  /// Point of the meridian in the (x, sigma) half-plane; only for shapes symmetric about x.
  Eigen::Vector2d meridian(double theta) const;
  /// Point of the surface; theta in [0, pi], phi in [0, 2 pi).
  Eigen::Vector3d surface(double theta, double phi) const;
  /// Whether the shape is a body of revolution about x (sphere, biconcave, spheroid with b = c,
  /// modes of order m = 0 only).
  bool is_axisymmetric() const;
  // Unscaled biconcave profile with R0 = 1, eq. (5.5): x = +-(1/2) sqrt(1 - s^2)(0.207 + 2.003 s^2
  // - 1.123 s^4), s = sigma / R0; with s = sin(theta) the square root becomes |cos theta|.
  static Eigen::Vector2d unit_biconcave(double theta);

 private:

  /// 1 + sum epsilon_lm Y_lm at the polar angle from +x and the azimuth (kind modes).
  double mode_factor(double polar, double azimuth) const;

  ShapeKind kind_;
  Eigen::Vector3d axes_;           // scaled semi-axes (ellipsoids)
  double scale_ = 1.0;             // R0 of the biconcave disk, R of a modes shape
  std::vector<ShapeMode> modes_;   // kind modes
};

/// Volume of the unscaled (R0 = 1) biconcave disk, by Gauss quadrature of pi sigma^2 dx: 1.5694...
/// (the paper quotes V_c = 1.574 R0^3 for red cells).
double unit_biconcave_volume();

}  // namespace bendcap
