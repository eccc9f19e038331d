// The range and combination checks of the shared parameters (common/config_schema.hpp), which
// each solver's first_problem runs around its own.

#include "common/config_schema.hpp"

#include <algorithm>
#include <cmath>

#include "common/config_problem.hpp"
#include "common/output.hpp"
#include "common/time_steps.hpp"

namespace bendcap {
namespace config_detail {
namespace {

// The sane range of sizes: shape.axes entries (ratios), their spread, shape.equivalent_radius.
constexpr double kMinAxis = 1e-3, kMaxAxis = 1e3, kMaxAxisRatio = 1e3;
constexpr double kMinRadius = 1e-6, kMaxRadius = 1e6;
constexpr int kMaxModeDegree = 16;  // shape.modes: finer than any level-5 mesh resolves

void check_physics(const RunParams& p, Checker& c) {
  c.in_range(positive(p.fluid.viscosity), "fluid.viscosity", p.fluid.viscosity, "a number > 0");
  c.in_range(positive(p.fluid.viscosity_ratio), "fluid.viscosity_ratio", p.fluid.viscosity_ratio,
             "a number > 0");

  // Sizes in a sane range: the shape code multiplies three axes and takes cube roots, which
  // underflow or overflow far before the limits of a double; axes past 1e3 to 1 resolve nothing.
  const auto [axis_min, axis_max] = std::minmax_element(p.shape.axes.begin(), p.shape.axes.end());
  c.in_range(all(p.shape.axes, [](double v) { return v >= kMinAxis && v <= kMaxAxis; }) &&
                 *axis_max <= kMaxAxisRatio * *axis_min,
             "shape.axes", p.shape.axes, "3 numbers in [1e-3, 1e3], the largest at most 1e3 times the smallest");
  c.require(p.shape.kind == ShapeKind::spheroid || p.shape.axes == ShapeParams{}.axes, "shape.axes",
            toml_text(p.shape.axes), "used only by shape.kind = \"spheroid\"",
            "no shape.axes with shape.kind = " + toml_text(p.shape.kind));
  // A modes shape: degrees up to kMaxModeDegree, and sum |amplitude| < 1, which keeps r > 0
  // (|Y_lm| <= 1 in the normalisation of common/surface_harmonics.hpp).
  double amplitude_sum = 0.0;
  bool modes_valid = true;
  for (const ShapeMode& m : p.shape.modes) {
    amplitude_sum += std::abs(m.amplitude);
    modes_valid = modes_valid && m.degree >= 1 && m.degree <= kMaxModeDegree && std::abs(m.order) <= m.degree &&
                  std::isfinite(m.amplitude);
  }
  c.require(modes_valid && amplitude_sum < 1.0, "shape.modes", toml_text(p.shape.modes),
            "[l, m, amplitude] with 1 <= l <= " + std::to_string(kMaxModeDegree) +
                ", |m| <= l, finite amplitudes whose absolute values sum to less than 1",
            "");
  c.require((p.shape.kind == ShapeKind::modes) == !p.shape.modes.empty(), "shape.modes", toml_text(p.shape.modes),
            p.shape.kind == ShapeKind::modes ? "shape.kind = \"modes\" needs at least one mode"
                                             : "used only by shape.kind = \"modes\"",
            p.shape.kind == ShapeKind::modes ? "e.g. modes = [[2, 0, 0.01]]"
                                             : "no shape.modes with shape.kind = " + toml_text(p.shape.kind));
  c.in_range(p.shape.equivalent_radius >= kMinRadius && p.shape.equivalent_radius <= kMaxRadius,
             "shape.equivalent_radius", p.shape.equivalent_radius, "a number in [1e-6, 1e6]");
  c.in_range(all(p.shape.rotation, finite), "shape.rotation", p.shape.rotation, "3 finite angles");

  c.in_range(non_negative(p.membrane.elastic_modulus), "membrane.elastic_modulus",
             p.membrane.elastic_modulus, "a number >= 0");
  c.in_range(finite(p.membrane.skalak_c) && p.membrane.skalak_c > -0.5, "membrane.skalak_c",
             p.membrane.skalak_c, "a number > -0.5");
  c.in_range(non_negative(p.membrane.surface_tension), "membrane.surface_tension",
             p.membrane.surface_tension, "a number >= 0");

  c.in_range(non_negative(p.bending.modulus), "bending.modulus", p.bending.modulus, "a number >= 0");
  c.in_range(p.bending.poisson_ratio > -1 && p.bending.poisson_ratio <= 0.5, "bending.poisson_ratio",
             p.bending.poisson_ratio, "a number in (-1, 0.5]");

  c.in_range(non_negative(p.flow.rate), "flow.rate", p.flow.rate, "a number >= 0");
}

void check_time_and_output(const RunParams& p, Checker& c) {
  c.in_range(positive(p.time.dt), "time.dt", p.time.dt, "a number > 0");
  c.in_range(non_negative(p.time.t_end), "time.t_end", p.time.t_end, "a number >= 0");
  // t_end / dt whole steps: at most kMaxSteps. (A dt longer than t_end is fine: the run takes one
  // step of t_end.) The message names time.dt when it differs from its default (so was set), else
  // time.t_end.
  const bool times_ok = positive(p.time.dt) && non_negative(p.time.t_end);
  const bool steps_ok = times_ok && p.time.t_end / p.time.dt <= kMaxSteps;
  const bool dt_set = p.time.dt != TimeParams{}.dt;
  if (times_ok && !steps_ok) {
    if (dt_set)
      c.require(false, "time.dt", toml_text(p.time.dt), "too many steps to reach time.t_end = " + toml_text(p.time.t_end),
                "t_end / dt <= 1e9 steps: dt >= " + toml_text(p.time.t_end / kMaxSteps));
    else
      c.require(false, "time.t_end", toml_text(p.time.t_end), "too many steps of time.dt = " + toml_text(p.time.dt),
                "t_end / dt <= 1e9 steps: t_end <= " + toml_text(p.time.dt * kMaxSteps));
  }
  c.in_range(positive(p.time.volume_change_limit), "time.volume_change_limit", p.time.volume_change_limit,
             "a number > 0");
  c.in_range(non_negative(p.time.tolerance) && p.time.tolerance < 1.0, "time.tolerance", p.time.tolerance,
             "a number in [0, 1) (0: fixed steps)");
  c.require(p.time.tolerance == 0.0 || p.time.integrator == IntegratorKind::ros2, "time.tolerance",
            toml_text(p.time.tolerance), "sub-steps chosen by the local error are ros2's only",
            "time.integrator = \"ros2\", or time.tolerance = 0");

  c.in_range(positive(p.output.every), "output.every", p.output.every, "a number > 0");
  c.in_range(all(p.output.snapshots, non_negative), "output.snapshots", p.output.snapshots,
             "times >= 0");
  if (steps_ok && all(p.output.snapshots, non_negative)) {
    // Snapshots at different steps must get different file names (snapshot_stamp: 4 decimals).
    const double dt = step_length(p.time);
    const std::vector<double>& ts = p.output.snapshots;  // ascending
    for (std::size_t i = 1; i < ts.size() && ts[i] <= p.time.t_end + 1e-12; ++i) {
      const long a = snapshot_step(ts[i - 1], dt), b = snapshot_step(ts[i], dt);
      const std::string name = snapshot_stamp(double(b) * dt);
      c.require(a == b || snapshot_stamp(double(a) * dt) != name, "output.snapshots", toml_text(ts),
                "times " + toml_text(ts[i - 1]) + " and " + toml_text(ts[i]) + " would write the same snapshot files (" +
                    name + ": file names keep 4 decimals)",
                "snapshot times at least 1e-4 apart");
    }
  }
  c.in_range(non_negative(p.output.checkpoint_every), "output.checkpoint_every", p.output.checkpoint_every,
             "a number >= 0 (0: checkpoint only at the end and on an interruption)");
}

/// Something must drive or restore the capsule.
void check_something_moves(const RunParams& p, Checker& c) {
  const FlowKind flow = p.flow.kind;
  const bool driven = flow != FlowKind::quiescent && p.flow.rate > 0;
  const bool restored = (p.membrane.law != MembraneLawKind::none && p.membrane.elastic_modulus > 0) ||
                        p.bending.modulus > 0 || p.membrane.surface_tension > 0;
  c.require(driven || restored, "flow.kind", toml_text(flow), "nothing drives or restores the capsule",
            "a flow with rate > 0, or a restoring force: membrane.elastic_modulus > 0 (with a "
            "membrane.law), bending.modulus > 0 or membrane.surface_tension > 0");
}

}  // namespace

std::optional<Problem> first_problem(const RunParams& p, const std::function<void(Checker&)>& discretization,
                                     const std::function<void(Checker&)>& combination) {
  Checker c;
  check_physics(p, c);
  discretization(c);
  check_time_and_output(p, c);
  combination(c);
  check_something_moves(p, c);
  return c.first();
}

}  // namespace config_detail
}  // namespace bendcap
