#pragma once
// Bending moments of the membrane.
//  * cartesian: eq. (4.6) of [Pozrikidis2001], m = kappa_B (B - kappa_m^R P), for reference
//    shapes of uniform curvature (flat: kappa_m^R = 0; sphere: kappa_m^R = 1/a_eq).
//  * zarda: eqs. (4.7)-(4.8) (Zarda, Chien & Skalak 1977), axisymmetric only:
//      K_s = lambda_s kappa_s - kappa_s^R,  K_phi = lambda_phi kappa_phi - kappa_phi^R,
//      m_s = kappa_B / lambda_phi (K_s + nu K_phi),  m_phi = kappa_B / lambda_s (K_phi + nu K_s).
//  * zarda_reduced: (4.8) with the stretches replaced by 1 and nu = 0, the form the paper used
//    for its axisymmetric comparison (section 5): m_s = kappa_B (kappa_s - kappa_s^R).
// Curvatures are positive on a sphere with the outward normal (B = P / a).

#include <Eigen/Core>
#include <array>

#include "common/parameters.hpp"

namespace bendcap {

struct BendingLaw {
  BendingLawKind kind = BendingLawKind::cartesian;
  double modulus = 0.0;        ///< kappa_B [force * length]
  double poisson_ratio = 0.0;  ///< nu (zarda only)

  static BendingLaw from_params(const BendingParams& p);

  /// Principal moments (m_s, m_phi) of an axisymmetric membrane from the principal curvatures,
  /// the stretches and the reference curvatures (kappa_s^R, kappa_phi^R). For the cartesian law the
  /// reference mean curvature is (kappa_s^R + kappa_phi^R) / 2.
  std::array<double, 2> principal_moments(double kappa_s, double kappa_phi, double lambda_s, double lambda_phi,
                                          double kappa_s_ref, double kappa_phi_ref) const;

  /// Moment tensor of eq. (4.6) [3 x 3] from the curvature tensor B and the projector P (cartesian only).
  Eigen::Matrix3d moment_tensor(const Eigen::Matrix3d& B, const Eigen::Matrix3d& P, double kappa_m_ref) const;
};

/// Reference curvature of the bending law for a uniform-curvature reference: 0 (flat) or 1/a_eq (sphere).
double uniform_reference_curvature(BendingReference reference, double equivalent_radius);

}  // namespace bendcap
