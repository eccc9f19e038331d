#pragma once
// Eq. (2.2) of [Pozrikidis2001], the boundary-integral equation both solvers solve for the
// velocity u of the membrane, with S the single layer of the traction jump Δf and A the double
// layer of u (each solver's own discretisation):
//   (I - K) u = 2/(1 + λ) u_inf - S / (4 π μ (1 + λ)),   K = (1 - λ)/(1 + λ) A / (4 π);
// at λ = 1, K = 0 and u = u_inf - S / (8 π μ).

#include <numbers>

namespace bendcap {

struct VelocityEquation {
  double mu;      ///< ambient viscosity
  double lambda;  ///< viscosity ratio

  /// λ = 1: no double layer, u is explicit.
  bool explicit_velocity() const { return lambda == 1.0; }
  /// u = u_inf - S / (8 π μ), the solution at λ = 1.
  template <class V>
  V single_layer_velocity(const V& u_inf, const V& S) const {
    return u_inf - S / (8.0 * std::numbers::pi * mu);
  }
  /// The factor of A in K.
  double double_layer_factor() const { return (1.0 - lambda) / (1.0 + lambda) / (4.0 * std::numbers::pi); }
  /// The right-hand side 2/(1 + λ) u_inf - S / (4 π μ (1 + λ)).
  template <class V>
  V right_hand_side(const V& u_inf, const V& S) const {
    return 2.0 / (1.0 + lambda) * u_inf - S / (4.0 * std::numbers::pi * mu * (1.0 + lambda));
  }
};

}  // namespace bendcap
