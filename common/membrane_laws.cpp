#include "common/membrane_laws.hpp"

#include <cmath>

namespace bendcap {

MembraneLaw MembraneLaw::from_params(const MembraneParams& p) {
  return {p.law, p.elastic_modulus, p.skalak_c, p.surface_tension};
}

TensionCoefficients MembraneLaw::coefficients(double J, double I1) const {
  const double G_s = elastic_modulus / 3.0;
  TensionCoefficients c;
  switch (kind) {
    case MembraneLawKind::pozrikidis2001: {
      // W = (E_s/3)(-L1 + L2 + L1^2), L1 = ln J, L2 = I1/2 - 1 (eqs. 4.4-4.5);
      // tau = (1/J)(dW/dL1 P + dW/dL2 V^2) (eq. 4.3).
      const double L1 = std::log(J);
      c.a = G_s * (2.0 * L1 - 1.0) / J;
      c.b = G_s / J;
      break;
    }
    case MembraneLawKind::neo_hookean:
      // tau_i = (G_s / J)(lambda_i^2 - 1 / J^2).
      c.a = -G_s / (J * J * J);
      c.b = G_s / J;
      break;
    case MembraneLawKind::skalak:
      // tau_i = (G_s / J)[lambda_i^2 (lambda_i^2 - 1) + C J^2 (J^2 - 1)] (Skalak et al. 1973),
      // with lambda_i^4 = I1 lambda_i^2 - J^2 (Cayley-Hamilton in the tangent plane).
      c.a = G_s * J * (skalak_c * (J * J - 1.0) - 1.0);
      c.b = G_s * (I1 - 1.0) / J;
      break;
    case MembraneLawKind::none:
      break;
  }
  c.a += surface_tension;
  return c;
}

std::array<double, 2> MembraneLaw::principal_tensions(double lambda_1, double lambda_2) const {
  const TensionCoefficients c = coefficients(lambda_1 * lambda_2, lambda_1 * lambda_1 + lambda_2 * lambda_2);
  return {c.a + c.b * lambda_1 * lambda_1, c.a + c.b * lambda_2 * lambda_2};
}

}  // namespace bendcap
