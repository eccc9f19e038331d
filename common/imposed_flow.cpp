#include "common/imposed_flow.hpp"

#include <stdexcept>

namespace bendcap {

Eigen::Vector3d imposed_velocity(const FlowParams& flow, const Eigen::Vector3d& x) {
  const double k = flow.rate;
  switch (flow.kind) {
    case FlowKind::quiescent:
      return Eigen::Vector3d::Zero();
    case FlowKind::simple_shear:
      return {k * x(1), 0.0, 0.0};
    case FlowKind::uniaxial_extension:
      return {k * x(0), -0.5 * k * x(1), -0.5 * k * x(2)};
    case FlowKind::planar_extension:
      return {k * x(0), -k * x(1), 0.0};
  }
  throw std::logic_error("imposed_velocity: unknown flow");
}

Eigen::Vector2d imposed_velocity_axisymmetric(const FlowParams& flow, const Eigen::Vector2d& x) {
  switch (flow.kind) {
    case FlowKind::quiescent:
      return Eigen::Vector2d::Zero();
    case FlowKind::uniaxial_extension:
      return {flow.rate * x(0), -0.5 * flow.rate * x(1)};
    default:
      throw std::invalid_argument("imposed_velocity_axisymmetric: the flow is not symmetric about the x-axis");
  }
}

}  // namespace bendcap
