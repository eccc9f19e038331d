#pragma once
// Lamb's linear relaxation rates of the shape modes of a nearly spherical capsule
// (docs/bending_mode_theory.md, section 0): r = a [1 + epsilon(t) Y_l], d epsilon/dt = -s epsilon.

namespace bendcap {

/// Bending alone (m = kappa_B B, law 4.6, flat reference, E_s = 0), viscosity ratio lambda:
///   s_l = (l-1) l (l+1) (l+2) [l (l+2)(2l-1) + (l^2-1)(2l+3) lambda]
///         / ([2(l^2-1) lambda + 2l^2 + 1] [(2l^2+4l+3) lambda + 2l(l+2)])   in kappa_B / (mu a^3).
/// s_2(1) = 72/35; at lambda = 1, s_l = (l-1) l (l+1)(l+2)(2l^2+2l-3) / ((2l-1)(2l+1)(2l+3)).
inline double lamb_bending_rate(int l, double lambda = 1.0) {
  const double L = l;
  const double numerator = (L - 1) * L * (L + 1) * (L + 2) * (L * (L + 2) * (2 * L - 1) + (L * L - 1) * (2 * L + 3) * lambda);
  const double denominator = (2 * (L * L - 1) * lambda + 2 * L * L + 1) * ((2 * L * L + 4 * L + 3) * lambda + 2 * L * (L + 2));
  return numerator / denominator;
}

}  // namespace bendcap
