#pragma once
// Explicit one-step time integrators for dy/dt = f(t, y) on an Eigen vector state:
// explicit Euler (the paper's, section 5), Heun's second-order method, classical RK4.

#include <Eigen/Core>

#include "common/parameters.hpp"

namespace bendcap {

/// Number of velocity (right-hand side) evaluations per step.
constexpr int evaluations_per_step(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::euler: return 1;
    case IntegratorKind::rk2: return 2;
    case IntegratorKind::rk4: return 4;
  }
  return 0;
}

/// Advances y from t to t + dt in place. rhs(t, y) returns dy/dt as an Eigen::VectorXd.
template <class Rhs>
void advance(IntegratorKind kind, Eigen::VectorXd& y, double t, double dt, Rhs&& rhs) {
  switch (kind) {
    case IntegratorKind::euler:
      y += dt * rhs(t, y);
      return;
    case IntegratorKind::rk2: {
      const Eigen::VectorXd k1 = rhs(t, y);
      const Eigen::VectorXd k2 = rhs(t + dt, Eigen::VectorXd(y + dt * k1));
      y += 0.5 * dt * (k1 + k2);
      return;
    }
    case IntegratorKind::rk4: {
      const Eigen::VectorXd k1 = rhs(t, y);
      const Eigen::VectorXd k2 = rhs(t + 0.5 * dt, Eigen::VectorXd(y + 0.5 * dt * k1));
      const Eigen::VectorXd k3 = rhs(t + 0.5 * dt, Eigen::VectorXd(y + 0.5 * dt * k2));
      const Eigen::VectorXd k4 = rhs(t + dt, Eigen::VectorXd(y + dt * k3));
      y += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      return;
    }
  }
}

}  // namespace bendcap
