#include "axisym/config.hpp"

#include <algorithm>
#include <string>

namespace bendcap::axisym {
namespace {

using config_detail::all;
using config_detail::Checker;
using config_detail::non_negative;
using config_detail::toml_text;

void check_discretization(const Discretization& d, Checker& c) {
  c.in_range(d.elements >= 8 && d.elements <= 4096, "discretization.elements", d.elements, "an integer in 8..4096");
  c.in_range(d.quadrature_points >= 1 && d.quadrature_points <= 20, "discretization.quadrature_points",
             d.quadrature_points, "an integer in 1..20 for axisym");
  c.in_range(non_negative(d.filter), "discretization.filter", d.filter, "a number >= 0");
}

/// What only the 3D solver can do: a capsule that is not symmetric about the x axis.
void check_axisymmetry(const Params& p, Checker& c) {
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
}

}  // namespace

std::vector<ConfigField> config_fields(Params& p) {
  std::vector<ConfigField> fields = config_detail::shared_fields(p);
  fields.insert(fields.end(), {BENDCAP_CONFIG_FIELD(p, discretization, elements),
                               BENDCAP_CONFIG_FIELD(p, discretization, quadrature_points),
                               BENDCAP_CONFIG_FIELD(p, discretization, filter),
                               BENDCAP_CONFIG_FIELD(p, discretization, elliptic_integrals)});
  return fields;
}

std::optional<config_detail::Problem> first_problem(const Params& p) {
  return config_detail::first_problem(
      p, [&p](Checker& c) { check_discretization(p.discretization, c); }, [&p](Checker& c) { check_axisymmetry(p, c); });
}

std::span<const std::string_view> former_keys(const Params&) {
  static constexpr std::string_view keys[] = {
      "discretization.level",          "discretization.linear_solver",    "discretization.symmetry",
      "discretization.node_motion",    "discretization.bending_operator", "discretization.load_smoothing",
      "discretization.harmonic_degree", "output.vtk"};
  return keys;
}

}  // namespace bendcap::axisym
