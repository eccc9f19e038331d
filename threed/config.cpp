#include "threed/config.hpp"

#include <algorithm>
#include <string>

#include "threed/mesh.hpp"

namespace bendcap::threed {
namespace {

using config_detail::Checker;
using config_detail::toml_text;

void check_discretization(const Discretization& d, Checker& c) {
  c.in_range(d.level >= 0 && d.level <= kMaxLevel, "discretization.level", d.level,
             "an integer in 0.." + std::to_string(kMaxLevel));
  c.in_range(d.quadrature_points >= 1 && d.quadrature_points <= 8, "discretization.quadrature_points",
             d.quadrature_points, "an integer in 1..8 for threed");
  c.in_range(d.load_smoothing >= 0 && d.load_smoothing <= 64, "discretization.load_smoothing", d.load_smoothing,
             "an integer in 0..64");
  c.in_range(d.harmonic_degree >= 0 && d.harmonic_degree <= 200, "discretization.harmonic_degree",
             d.harmonic_degree, "an integer in 0..200 (0: chosen by the level)");
}

/// What needs a shape symmetric about z = 0, what normal node motion loses, and the laws of the
/// axisymmetric solver.
void check_combination(const Params& p, Checker& c) {
  const Discretization& d = p.discretization;
  // Every shape and flow here is symmetric about z = 0 unless the shape is turned about x or y,
  // or has a mode odd in z (m < 0: sin(|m| phi), phi measured from y toward z).
  c.require(d.symmetry == SymmetryKind::none || (p.shape.rotation[0] == 0 && p.shape.rotation[1] == 0),
            "shape.rotation", toml_text(p.shape.rotation), "symmetry z0 needs a shape symmetric about z = 0",
            "rotation about z only: [0.0, 0.0, angle]");
  c.require(d.symmetry == SymmetryKind::none ||
                std::all_of(p.shape.modes.begin(), p.shape.modes.end(), [](const ShapeMode& m) { return m.order >= 0; }),
            "shape.modes", toml_text(p.shape.modes), "symmetry z0 needs modes with m >= 0 (m < 0 is odd in z)",
            "symmetry = \"none\", or m >= 0");
  c.require(d.node_motion == NodeMotion::material || p.membrane.law == MembraneLawKind::none ||
                p.membrane.elastic_modulus == 0,
            "discretization.node_motion", toml_text(d.node_motion),
            "normal node motion loses the material points the elastic tensions need",
            "material, or membrane.law = \"none\" / elastic_modulus = 0");
  const long nodes = mesh_node_count(std::clamp(d.level, 0, kMaxLevel));
  c.require(d.harmonic_degree == 0 || d.bending_operator == BendingOperator::spectral,
            "discretization.harmonic_degree", toml_text(d.harmonic_degree),
            "harmonic_degree is used only by the spectral bending_operator", "0, or bending_operator = \"spectral\"");
  c.require(long(d.harmonic_degree + 1) * (d.harmonic_degree + 1) <= nodes, "discretization.harmonic_degree",
            toml_text(d.harmonic_degree),
            "(degree + 1)^2 coefficients need at least as many nodes (" + std::to_string(nodes) + " at level " +
                std::to_string(d.level) + ")",
            "0 (chosen by the level)");
  c.require(p.bending.law == BendingLawKind::cartesian, "bending.law", toml_text(p.bending.law),
            std::string(name_of(p.bending.law)) + " is an axisym law", "cartesian with threed");
  c.require(p.bending.reference != BendingReference::initial, "bending.reference",
            toml_text(p.bending.reference), "initial is axisym only", "flat or sphere with threed");
}

}  // namespace

std::vector<ConfigField> config_fields(Params& p) {
  std::vector<ConfigField> fields = config_detail::shared_fields(p);
  fields.insert(fields.end(), {BENDCAP_CONFIG_FIELD(p, discretization, level),
                               BENDCAP_CONFIG_FIELD(p, discretization, quadrature_points),
                               BENDCAP_CONFIG_FIELD(p, discretization, linear_solver),
                               BENDCAP_CONFIG_FIELD(p, discretization, symmetry),
                               BENDCAP_CONFIG_FIELD(p, discretization, node_motion),
                               BENDCAP_CONFIG_FIELD(p, discretization, bending_operator),
                               BENDCAP_CONFIG_FIELD(p, discretization, load_smoothing),
                               BENDCAP_CONFIG_FIELD(p, discretization, harmonic_degree),
                               ConfigField{"output", "vtk", field_target(p.vtk)}});
  return fields;
}

std::optional<config_detail::Problem> first_problem(const Params& p) {
  return config_detail::first_problem(
      p, [&p](Checker& c) { check_discretization(p.discretization, c); }, [&p](Checker& c) { check_combination(p, c); });
}

std::span<const std::string_view> former_keys(const Params&) {
  static constexpr std::string_view keys[] = {"discretization.elements", "discretization.filter",
                                              "discretization.elliptic_integrals"};
  return keys;
}

}  // namespace bendcap::threed
