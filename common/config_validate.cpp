// Range and combination checks of a resolved configuration: config.hpp's validate(), and the
// checks parse_config applies before it locates the first problem in its sources.

#include "common/config.hpp"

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

/// Collects the first failed requirement.
class Checker {
 public:
  /// Records Problem{key, what, got, expected} unless `ok`, if nothing failed before.
  /// Callers write `ok` so that NaN fails it.
  void require(bool ok, std::string_view key, const std::string& got, std::string_view what,
               std::string_view expected) {
    if (ok || first_) return;
    first_ = Problem{.key = std::string(key), .what = std::string(what), .got = got,
                     .expected = std::string(expected)};
  }
  /// The common case: a value out of its range.
  template <class T>
  void in_range(bool ok, std::string_view key, const T& value, std::string_view expected) {
    require(ok, key, toml_text(value), "out of range", expected);
  }
  const std::optional<Problem>& first() const { return first_; }

 private:
  std::optional<Problem> first_;
};

bool positive(double v) { return std::isfinite(v) && v > 0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0; }
bool finite(double v) { return std::isfinite(v); }
template <class Pred>
bool all(std::span<const double> v, Pred pred) {
  return std::all_of(v.begin(), v.end(), pred);
}

// Each group of checks records into c only if nothing failed before: called in this order,
// they find the same first problem as one list.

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

void check_discretization(const RunParams& p, SolverKind solver, Checker& c) {
  const bool axisym = solver == SolverKind::axisym;
  const DiscretizationParams& d = p.discretization;
  c.in_range(d.level >= 0 && d.level <= 5, "discretization.level", d.level, "an integer in 0..5");
  c.in_range(d.elements >= 8 && d.elements <= 4096, "discretization.elements", d.elements,
             "an integer in 8..4096");
  const int max_points = axisym ? 20 : 8;
  c.in_range(d.quadrature_points >= 1 && d.quadrature_points <= max_points,
             "discretization.quadrature_points", d.quadrature_points,
             "an integer in 1.." + std::to_string(max_points) + " for " +
                 std::string(name_of(solver)));
  c.in_range(non_negative(d.filter), "discretization.filter", d.filter, "a number >= 0");
  c.in_range(d.load_smoothing >= 0 && d.load_smoothing <= 64, "discretization.load_smoothing", d.load_smoothing,
             "an integer in 0..64");
  c.in_range(d.harmonic_degree >= 0 && d.harmonic_degree <= 200, "discretization.harmonic_degree",
             d.harmonic_degree, "an integer in 0..200 (0: chosen by the level)");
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

/// What only the 3D solver can do, refused for axisym.
void check_axisym_combination(const RunParams& p, Checker& c) {
  const FlowKind flow = p.flow.kind;
  c.require(flow != FlowKind::simple_shear && flow != FlowKind::planar_extension, "flow.kind",
            toml_text(flow), std::string(name_of(flow)) + " needs the 3D solver",
            "quiescent or uniaxial_extension with axisym");
  c.require(p.shape.kind != ShapeKind::spheroid || p.shape.axes[1] == p.shape.axes[2], "shape.axes",
            toml_text(p.shape.axes), "axisym needs axes[1] == axes[2] (symmetry about x)", "");
  c.require(std::all_of(p.shape.modes.begin(), p.shape.modes.end(), [](const ShapeMode& m) { return m.order == 0; }),
            "shape.modes", toml_text(p.shape.modes), "axisym takes zonal modes only (m = 0: symmetry about x)", "");
  c.require(all(p.shape.rotation, [](double a) { return a == 0; }), "shape.rotation",
            toml_text(p.shape.rotation), "axisym takes no rotation",
            "[0.0, 0.0, 0.0]: the axis of symmetry is x");
  c.require(p.discretization.symmetry == SymmetryKind::none, "discretization.symmetry",
            toml_text(p.discretization.symmetry), "symmetry is a 3D option", "none with axisym");
  c.require(p.discretization.node_motion == NodeMotion::material, "discretization.node_motion",
            toml_text(p.discretization.node_motion), "node_motion is a 3D option", "material with axisym");
  c.require(p.discretization.bending_operator == DiscretizationParams{}.bending_operator,
            "discretization.bending_operator", toml_text(p.discretization.bending_operator),
            "bending_operator is a 3D option", "no bending_operator with axisym");
  c.require(p.discretization.harmonic_degree == 0, "discretization.harmonic_degree",
            toml_text(p.discretization.harmonic_degree), "harmonic_degree is a 3D option", "0 with axisym");
  c.require(p.discretization.load_smoothing == 0, "discretization.load_smoothing",
            toml_text(p.discretization.load_smoothing), "load_smoothing is a 3D option", "0 with axisym");
}

/// What only the axisymmetric solver can do, and what needs a symmetric shape, refused for threed.
void check_threed_combination(const RunParams& p, Checker& c) {
  c.require(p.discretization.elliptic_integrals == DiscretizationParams{}.elliptic_integrals,
            "discretization.elliptic_integrals", toml_text(p.discretization.elliptic_integrals),
            "elliptic_integrals is an axisym option (the 3D kernels need none)", "no elliptic_integrals with threed");
  // Every shape and flow here is symmetric about z = 0 unless the shape is turned about x or y,
  // or has a mode odd in z (m < 0: sin(|m| phi), phi measured from y toward z).
  c.require(p.discretization.symmetry == SymmetryKind::none ||
                (p.shape.rotation[0] == 0 && p.shape.rotation[1] == 0),
            "shape.rotation", toml_text(p.shape.rotation),
            "symmetry z0 needs a shape symmetric about z = 0", "rotation about z only: [0.0, 0.0, angle]");
  c.require(p.discretization.symmetry == SymmetryKind::none ||
                std::all_of(p.shape.modes.begin(), p.shape.modes.end(), [](const ShapeMode& m) { return m.order >= 0; }),
            "shape.modes", toml_text(p.shape.modes), "symmetry z0 needs modes with m >= 0 (m < 0 is odd in z)",
            "symmetry = \"none\", or m >= 0");
  c.require(p.discretization.node_motion == NodeMotion::material ||
                p.membrane.law == MembraneLawKind::none || p.membrane.elastic_modulus == 0,
            "discretization.node_motion", toml_text(p.discretization.node_motion),
            "normal node motion loses the material points the elastic tensions need",
            "material, or membrane.law = \"none\" / elastic_modulus = 0");
  const DiscretizationParams& d3 = p.discretization;
  const long nodes = 16L * (1L << (2 * std::clamp(d3.level, 0, 5))) + 2;  // threed/mesh.hpp
  c.require(d3.harmonic_degree == 0 || d3.bending_operator == BendingOperator::spectral,
            "discretization.harmonic_degree", toml_text(d3.harmonic_degree),
            "harmonic_degree is used only by the spectral bending_operator", "0, or bending_operator = \"spectral\"");
  c.require(long(d3.harmonic_degree + 1) * (d3.harmonic_degree + 1) <= nodes, "discretization.harmonic_degree",
            toml_text(d3.harmonic_degree),
            "(degree + 1)^2 coefficients need at least as many nodes (" + std::to_string(nodes) + " at level " +
                std::to_string(d3.level) + ")",
            "0 (chosen by the level)");
  c.require(p.bending.law == BendingLawKind::cartesian, "bending.law", toml_text(p.bending.law),
            std::string(name_of(p.bending.law)) + " is an axisym law", "cartesian with threed");
  c.require(p.bending.reference != BendingReference::initial, "bending.reference",
            toml_text(p.bending.reference), "initial is axisym only", "flat or sphere with threed");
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

std::optional<Problem> first_problem(const RunParams& p, SolverKind solver) {
  Checker c;
  check_physics(p, c);
  check_discretization(p, solver, c);
  check_time_and_output(p, c);
  if (solver == SolverKind::axisym)
    check_axisym_combination(p, c);
  else
    check_threed_combination(p, c);
  check_something_moves(p, c);
  return c.first();
}

}  // namespace config_detail

void validate(const RunParams& p, SolverKind solver) {
  if (const auto problem = config_detail::first_problem(p, solver)) throw ConfigError(problem->message());
}

}  // namespace bendcap
