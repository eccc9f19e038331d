#pragma once
// In-plane elastic tensions of the membrane. Every law is written in the tensor form of
// eq. (4.3) of [Pozrikidis2001],
//     tau = a P + b V^2,
// with V^2 = F^S F^S^T the left Cauchy-Green tensor (eq. 4.2) and the coefficients a, b functions
// of the invariants J = lambda_1 lambda_2 (areal dilatation h_S) and I1 = lambda_1^2 + lambda_2^2.
// The principal tensions are then tau_i = a + b lambda_i^2. An isotropic surface tension gamma
// adds gamma to a.
//
// All laws share the small-strain limit tau_1 = (E_s/3)(4 e_1 + 2 e_2), i.e. surface shear
// modulus G_s = E_s / 3 (Barthes-Biesel & Rallison 1981); Skalak agrees with it for C = 1.

#include <array>

#include "common/parameters.hpp"

namespace bendcap {

/// Coefficients of tau = a P + b V^2.
struct TensionCoefficients {
  double a = 0.0;
  double b = 0.0;
};

struct MembraneLaw {
  MembraneLawKind kind = MembraneLawKind::none;
  double elastic_modulus = 0.0;  ///< E_s [force/length]
  double skalak_c = 1.0;         ///< C of the Skalak law
  double surface_tension = 0.0;  ///< isotropic gamma [force/length]

  static MembraneLaw from_params(const MembraneParams& p);

  /// Coefficients for the invariants J = lambda_1 lambda_2 > 0 and I1 = lambda_1^2 + lambda_2^2.
  TensionCoefficients coefficients(double J, double I1) const;

  /// Principal tensions (tau_1, tau_2) for principal stretches lambda_1, lambda_2 > 0.
  std::array<double, 2> principal_tensions(double lambda_1, double lambda_2) const;
};

}  // namespace bendcap
