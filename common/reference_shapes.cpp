#include "common/reference_shapes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/quadrature.hpp"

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

ReferenceShape::ReferenceShape(const ShapeParams& params) : kind_(params.kind) {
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
  }
}

bool ReferenceShape::is_axisymmetric() const { return axes_(1) == axes_(2); }

Eigen::Vector2d ReferenceShape::meridian(double theta) const {
  if (!is_axisymmetric()) throw std::logic_error("ReferenceShape::meridian: the shape is not axisymmetric about x");
  if (kind_ == ShapeKind::biconcave) return scale_ * unit_biconcave(theta);
  return {-axes_(0) * std::cos(theta), axes_(1) * std::sin(theta)};
}

Eigen::Vector3d ReferenceShape::surface(double theta, double phi) const {
  if (kind_ == ShapeKind::biconcave) {
    const Eigen::Vector2d p = scale_ * unit_biconcave(theta);
    return {p(0), p(1) * std::cos(phi), p(1) * std::sin(phi)};
  }
  return {-axes_(0) * std::cos(theta), axes_(1) * std::sin(theta) * std::cos(phi),
          axes_(2) * std::sin(theta) * std::sin(phi)};
}

}  // namespace bendcap
