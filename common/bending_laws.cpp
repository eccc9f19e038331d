#include "common/bending_laws.hpp"

#include <stdexcept>

namespace bendcap {

BendingLaw BendingLaw::from_params(const BendingParams& p) { return {p.law, p.modulus, p.poisson_ratio}; }

std::array<double, 2> BendingLaw::principal_moments(double kappa_s, double kappa_phi, double lambda_s,
                                                    double lambda_phi, double kappa_s_ref,
                                                    double kappa_phi_ref) const {
  switch (kind) {
    case BendingLawKind::cartesian: {
      // Eq. (4.6) in principal axes: m_i = kappa_B (kappa_i - kappa_m^R).
      const double kappa_m_ref = 0.5 * (kappa_s_ref + kappa_phi_ref);
      return {modulus * (kappa_s - kappa_m_ref), modulus * (kappa_phi - kappa_m_ref)};
    }
    case BendingLawKind::zarda: {
      // Eqs. (4.7)-(4.8).
      const double K_s = lambda_s * kappa_s - kappa_s_ref;
      const double K_phi = lambda_phi * kappa_phi - kappa_phi_ref;
      return {modulus / lambda_phi * (K_s + poisson_ratio * K_phi), modulus / lambda_s * (K_phi + poisson_ratio * K_s)};
    }
    case BendingLawKind::zarda_reduced:
      // Eq. (4.8) with lambda_s = lambda_phi = 1 and nu = 0 (section 5 of the paper).
      return {modulus * (kappa_s - kappa_s_ref), modulus * (kappa_phi - kappa_phi_ref)};
  }
  throw std::logic_error("BendingLaw::principal_moments: unknown law");
}

Eigen::Matrix3d BendingLaw::moment_tensor(const Eigen::Matrix3d& B, const Eigen::Matrix3d& P, double kappa_m_ref) const {
  if (kind != BendingLawKind::cartesian) throw std::logic_error("BendingLaw::moment_tensor: only the cartesian law (4.6) has a tensor form");
  return modulus * (B - kappa_m_ref * P);
}

double uniform_reference_curvature(BendingReference reference, double equivalent_radius) {
  switch (reference) {
    case BendingReference::flat:
      return 0.0;
    case BendingReference::sphere:
      return 1.0 / equivalent_radius;
    case BendingReference::initial:
      break;
  }
  throw std::logic_error("uniform_reference_curvature: the initial reference has no uniform curvature");
}

}  // namespace bendcap
