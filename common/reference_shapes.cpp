#include "common/reference_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/quadrature.hpp"
#include "common/surface_harmonics.hpp"

namespace bendcap {

Eigen::Vector2d ReferenceShape::unit_biconcave(double theta) {
  const double s = std::sin(theta);
  const double s2 = s * s;
  return {-0.5 * std::cos(theta) * (0.207 + 2.003 * s2 - 1.123 * s2 * s2), s};
}

double unit_biconcave_volume() {
  // V = int pi sigma^2 dx over theta in [0, pi]; the integrand is a trigonometric polynomial
  // of low degree, so a 32-point Gauss rule is exact to rounding.
  const QuadratureRule rule = gauss_legendre_unit(32);
  double volume = 0.0;
  for (int i = 0; i < rule.size(); ++i) {
    const double theta = std::numbers::pi * rule.nodes[i];
    const Eigen::Vector2d p = ReferenceShape::unit_biconcave(theta);
    // dx/dtheta, the derivative of unit_biconcave's x(theta).
    const double s = std::sin(theta), c = std::cos(theta);
    const double s2 = s * s;
    const double poly = 0.207 + 2.003 * s2 - 1.123 * s2 * s2;
    const double dpoly = (2.0 * 2.003 * s - 4.0 * 1.123 * s2 * s) * c;
    const double dx = 0.5 * s * poly - 0.5 * c * dpoly;
    volume += rule.weights[i] * std::numbers::pi * std::numbers::pi * p(1) * p(1) * dx;
  }
  return volume;
}

namespace {

/// The volume of r = 1 + sum epsilon_lm Y_lm, (1/3) int r^3 dOmega: Gauss-Legendre in cos(theta)
/// times the trapezoidal rule in phi, exact for r^3 (degree 3 l_max in both).
double unit_modes_volume(const std::vector<ShapeMode>& modes) {
  int max_degree = 0;
  for (const ShapeMode& m : modes) max_degree = std::max(max_degree, m.degree);
  const QuadratureRule rule = gauss_legendre_unit(3 * max_degree / 2 + 2);
  const int n_phi = 3 * max_degree + 1;
  double volume = 0.0;
  for (int i = 0; i < rule.size(); ++i) {
    const double theta = std::acos(2.0 * rule.nodes[i] - 1.0);
    for (int k = 0; k < n_phi; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / n_phi;
      double r = 1.0;
      for (const ShapeMode& m : modes) r += m.amplitude * surface_harmonic(m.degree, m.order, theta, phi);
      volume += rule.weights[i] * 2.0 * (2.0 * std::numbers::pi / n_phi) * r * r * r / 3.0;
    }
  }
  return volume;
}

}  // namespace

ReferenceShape::ReferenceShape(const ShapeParams& params) : kind_(params.kind), modes_(params.modes) {
  const double a_eq = params.equivalent_radius;
  switch (kind_) {
    case ShapeKind::sphere:
      axes_ = Eigen::Vector3d::Constant(a_eq);
      break;
    case ShapeKind::spheroid: {
      // Semi-axes proportional to params.axes with a b c = a_eq^3 (equal volume).
      const Eigen::Vector3d ratios(params.axes[0], params.axes[1], params.axes[2]);
      axes_ = ratios * (a_eq / std::cbrt(ratios.prod()));
      break;
    }
    case ShapeKind::biconcave:
      scale_ = a_eq * std::cbrt(4.0 * std::numbers::pi / 3.0 / unit_biconcave_volume());
      axes_ = Eigen::Vector3d(0.0, scale_, scale_);
      break;
    case ShapeKind::modes:
      scale_ = a_eq * std::cbrt(4.0 * std::numbers::pi / 3.0 / unit_modes_volume(modes_));
      axes_ = Eigen::Vector3d::Constant(scale_);
      break;
  }
}

bool ReferenceShape::is_axisymmetric() const {
  const auto zonal = [](const ShapeMode& m) { return m.order == 0; };
  return axes_(1) == axes_(2) && std::all_of(modes_.begin(), modes_.end(), zonal);
}

double ReferenceShape::mode_factor(double polar, double azimuth) const {
  double r = 1.0;
  for (const ShapeMode& m : modes_) r += m.amplitude * surface_harmonic(m.degree, m.order, polar, azimuth);
  return r;
}

Eigen::Vector2d ReferenceShape::meridian(double theta) const {
  if (!is_axisymmetric()) throw std::logic_error("ReferenceShape::meridian: the shape is not axisymmetric about x");
  if (kind_ == ShapeKind::biconcave) return scale_ * unit_biconcave(theta);
  // theta = 0 is the pole of smallest x: the polar angle from +x is pi - theta.
  if (kind_ == ShapeKind::modes) {
    return scale_ * mode_factor(std::numbers::pi - theta, 0.0) * Eigen::Vector2d(-std::cos(theta), std::sin(theta));
  }
  return {-axes_(0) * std::cos(theta), axes_(1) * std::sin(theta)};
}

Eigen::Vector3d ReferenceShape::surface(double theta, double phi) const {
  if (kind_ == ShapeKind::biconcave) {
    const Eigen::Vector2d p = scale_ * unit_biconcave(theta);
    return {p(0), p(1) * std::cos(phi), p(1) * std::sin(phi)};
  }
  if (kind_ == ShapeKind::modes) {
    const Eigen::Vector3d direction(-std::cos(theta), std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi));
    return scale_ * mode_factor(std::numbers::pi - theta, phi) * direction;
  }
  return {-axes_(0) * std::cos(theta), axes_(1) * std::sin(theta) * std::cos(phi),
          axes_(2) * std::sin(theta) * std::sin(phi)};
}

}  // namespace bendcap
