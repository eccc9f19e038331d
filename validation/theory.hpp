#pragma once
// Closed-form results the analytic checks compare against, as functions of a run's resolved
// configuration (so that no expected number is typed into a suite file).

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/mode_theory.hpp"
#include "validation/run_data.hpp"

namespace bendcap::validation {

/// Linear decay rate of the l = 2 shape mode of a drop with surface tension gamma:
/// s = 40 (lambda + 1) / ((2 lambda + 3)(19 lambda + 16)) gamma / (mu a) (Taylor; Rallison 1984).
inline double drop_l2_rate(double lambda, double gamma, double mu, double a) {
  return 40.0 * (lambda + 1.0) / ((2.0 * lambda + 3.0) * (19.0 * lambda + 16.0)) * gamma / (mu * a);
}

/// Linear decay rate of the mode of degree l of a capsule with bending alone (m = kappa_B B, flat
/// reference, E_s = 0), common/mode_theory.hpp in units: for l = 2,
/// s_2 = 24 (7 lambda + 8) / ((2 lambda + 3)(19 lambda + 16)) kappa_B / (mu a^3).
inline double bending_rate(int l, double lambda, double kappa_B, double mu, double a) {
  return lamb_bending_rate(l, lambda) * kappa_B / (mu * a * a * a);
}

/// Small-deformation Taylor parameter of a spherical capsule in simple shear with the law (4.5)
/// and the bending law (4.6) (flat or spherical reference alike):
///   D = (25/4) G / (1 + 24 kappa_hat),  G = mu k a / E_s,  kappa_hat = kappa_B / (a^2 E_s),
/// independent of lambda, first order in G (docs/small_deformation_bending.md; kappa_B = 0:
/// Barthes-Biesel & Rallison 1981).
inline double small_deformation_D(double mu, double k, double a, double E_s, double kappa_B) {
  return 6.25 * mu * k * a / (E_s * (1.0 + 24.0 * kappa_B / (a * a * E_s)));
}

/// The degree of a run's shape when it is one mode (shape.kind = "modes"); runtime_error otherwise.
inline int single_mode_degree(const RunData& run) {
  if (run.params.shape.kind != ShapeKind::modes || run.params.shape.modes.size() != 1)
    throw std::runtime_error(run.dir.string() + ": the theory \"bending_mode\" needs a shape of one mode (shape.kind = \"modes\")");
  return run.params.shape.modes.front().degree;
}

/// The theory value named in a suite file ("drop_l2", "bending_l2" — rates of the l = 2 mode;
/// "bending_mode" — the rate of the degree of the run's one shape mode; "bending_plus_tension_l2"
/// — the sum of the first two; "small_deformation_shear" — D), evaluated with the run's parameters.
inline double theory_value(const std::string& name, const RunData& run) {
  const RunParams& p = run.params;
  const double mu = p.fluid.viscosity, lambda = p.fluid.viscosity_ratio, a = p.shape.equivalent_radius;
  const double gamma = p.membrane.surface_tension, kappa_B = p.bending.modulus;
  if (name == "drop_l2") return drop_l2_rate(lambda, gamma, mu, a);
  if (name == "bending_l2") return bending_rate(2, lambda, kappa_B, mu, a);
  if (name == "bending_mode") return bending_rate(single_mode_degree(run), lambda, kappa_B, mu, a);
  if (name == "bending_plus_tension_l2") return drop_l2_rate(lambda, gamma, mu, a) + bending_rate(2, lambda, kappa_B, mu, a);
  if (name == "small_deformation_shear")
    return small_deformation_D(mu, p.flow.rate, a, p.membrane.elastic_modulus, kappa_B);
  throw std::runtime_error("unknown theory \"" + name + "\"");
}

/// The formula in words, for the report.
inline std::string theory_formula(const std::string& name) {
  if (name == "drop_l2") return "s = 40(λ+1)/((2λ+3)(19λ+16)) γ/(μa)";
  if (name == "bending_l2") return "s = 24(7λ+8)/((2λ+3)(19λ+16)) κ_B/(μa³)";
  if (name == "bending_mode")
    return "s_l = (l−1)l(l+1)(l+2)[l(l+2)(2l−1)+(l²−1)(2l+3)λ] / ([2(l²−1)λ+2l²+1][(2l²+4l+3)λ+2l(l+2)]) κ_B/(μa³)";
  if (name == "bending_plus_tension_l2") return "s = [24(7λ+8) κ_B/a² + 40(λ+1) γ]/((2λ+3)(19λ+16)μa)";
  if (name == "small_deformation_shear") return "D = (25/4) G / (1 + 24 κ̂), G = μka/E_s, κ̂ = κ_B/(a²E_s)";
  return name;
}

}  // namespace bendcap::validation
