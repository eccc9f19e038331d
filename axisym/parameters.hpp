#pragma once
// The axisymmetric solver's parameters: the shared physics and plumbing (common/parameters.hpp)
// and its own [discretization]. axisym/config.hpp reads and checks them.

#include <string_view>

#include "common/parameters.hpp"

namespace bendcap::axisym {

/// How the ring kernels evaluate K(k) and E(k) (axisym/ring_kernels.hpp): agm, the
/// arithmetic-geometric mean (fast, vectorised); gsl, GSL's Carlson forms (the reference the
/// quick suite holds agm to).
enum class EllipticIntegrals { agm, gsl };
inline constexpr Spelling<EllipticIntegrals> elliptic_integral_kinds[] = {BENDCAP_SPELL(EllipticIntegrals, agm),
                                                                        BENDCAP_SPELL(EllipticIntegrals, gsl)};
constexpr std::span<const Spelling<EllipticIntegrals>> spellings(EllipticIntegrals) { return elliptic_integral_kinds; }

/// [discretization] of the axisymmetric solver.
struct Discretization {
  int elements = 64;           ///< meridian elements (marker intervals) from pole to pole
  int quadrature_points = 6;   ///< Gauss points per element
  double filter = 36.0;        ///< exponential filter strength alpha (0 disables)
  EllipticIntegrals elliptic_integrals = EllipticIntegrals::agm;
};

/// The resolved configuration of an axisymmetric run.
struct Params : RunParams {
  static constexpr SolverKind solver = SolverKind::axisym;
  static constexpr std::string_view resolution_key = "discretization.elements";
  Discretization discretization;
};

}  // namespace bendcap::axisym
