#pragma once
// Runs of a capsule model for the tests: a near-spherical drop, the figure-2 spheroid, the decay
// rate of D, and the D_xy history of a sphere in shear (threed/tests, and the cross-solver tests
// of validation/tests).

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

#include "common/parameters.hpp"
#include "common/time_integrators.hpp"
#include "threed/capsule_model.hpp"
#include "threed/plane_trace.hpp"

namespace bendcap::threed::test {

/// A 1.02:1:1 prolate drop under surface tension 1 (E_s = 0), viscosity ratio lambda.
inline Params drop_params(double lambda, int level) {
  Params p;
  p.shape.kind = ShapeKind::spheroid;
  p.shape.axes = {1.02, 1.0, 1.0};  // eps = 0.02: well above the level-3 discretisation noise
  p.membrane.law = MembraneLawKind::none;
  p.membrane.surface_tension = 1.0;
  p.fluid.viscosity_ratio = lambda;
  p.discretization.level = level;
  return p;
}

/// The figure-2 spheroid of [Pozrikidis2001]: 1:2:2, bending alone (kappa_B = 1, E_s = 0), flat
/// reference, lambda = 1, quiescent.
inline Params figure2_params(int level) {
  Params p;
  p.shape.kind = ShapeKind::spheroid;
  p.shape.axes = {1.0, 2.0, 2.0};
  p.membrane.law = MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.discretization.level = level;
  return p;
}

/// Decay rate of D between t = 0 and t_end.
template <class Model>
double decay_rate(const Model& model, IntegratorKind integrator, double t_end, int steps) {
  Eigen::VectorXd y = model.initial_state();
  const double D0 = model.diagnostics(y).D;
  TimeStepper stepper(integrator);
  const double dt = t_end / steps;
  for (int s = 0; s < steps; ++s) stepper.advance(y, s * dt, dt, [&](double, const Eigen::VectorXd& v) { return model.velocity(v); });
  return -std::log(model.diagnostics(y).D / D0) / t_end;
}

/// D_xy(kt) of a spherical capsule in simple shear (law 4.5, no bending, lambda = 1).
inline std::vector<std::pair<double, double>> shear_history(double G, int level, double t_end, double dt) {
  Params p;
  p.shape.kind = ShapeKind::sphere;
  p.membrane.law = MembraneLawKind::pozrikidis2001;
  p.membrane.elastic_modulus = 1.0 / G;
  p.flow.kind = FlowKind::simple_shear;
  p.discretization.level = level;
  const CapsuleModel model(p);
  Eigen::VectorXd y = model.initial_state();
  TimeStepper stepper(IntegratorKind::rkc);
  std::vector<std::pair<double, double>> history{{0.0, 0.0}};
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) {
    stepper.advance(y, s * dt, dt, [&](double, const Eigen::VectorXd& v) { return model.velocity(v); });
    history.emplace_back((s + 1) * dt, trace_measures(z0_trace(model.mesh(), CapsuleModel::as_nodes(y))).D_xy);
  }
  return history;
}

}  // namespace bendcap::threed::test
