#pragma once
// Membrane mechanics on the meridian, at the markers: geometry and curvatures, stretches against
// the reference shape, elastic tensions, bending moments, the transverse shear tension q
// (eq. 3.15) and the traction jump Delta f (eq. 3.14) of [Pozrikidis2001].
//
// Conventions: s is the meridional arclength from the pole theta = 0; t_s = (x_s, sigma_s);
// the outward normal is n = (-sigma_s, x_s); kappa_s = x_ss sigma_s - sigma_ss x_s (dt_s/ds =
// -kappa_s n), kappa_phi = n_sigma / sigma = x_s / sigma; both are 1/a on a sphere of radius a.
// Poles (sigma = 0): kappa_phi, lambda_phi and the hoop terms are 0/0; their limits are used
// (kappa_phi -> kappa_s, lambda_phi -> lambda_s, g / sigma -> g_theta / sigma_theta).

#include <Eigen/Core>

#include "axisym/meridian_basis.hpp"
#include "common/bending_laws.hpp"
#include "common/membrane_laws.hpp"

namespace bendcap::axisym {

/// Spectral derivative matrices at the markers, built once.
struct NodeOperators {
  explicit NodeOperators(const MeridianBasis& basis);
  Eigen::MatrixXd even_d1, even_d2;  ///< even node values -> first/second theta-derivative
  Eigen::MatrixXd odd_d1, odd_d2;    ///< odd node values -> first/second theta-derivative
};

/// Geometry of the meridian at the markers.
struct MeridianGeometry {
  Eigen::VectorXd x, sigma;          ///< positions
  Eigen::VectorXd x_t, sigma_t;      ///< d/dtheta
  Eigen::VectorXd s_t;               ///< ds/dtheta
  Eigen::VectorXd kappa_s, kappa_phi;  ///< principal curvatures (meridional, azimuthal)
};

MeridianGeometry meridian_geometry(const NodeOperators& ops, const Eigen::VectorXd& x, const Eigen::VectorXd& sigma);

/// The reference state of the membrane at the markers: where each material point was unstressed.
struct MembraneReference {
  Eigen::VectorXd s_t;                 ///< reference ds/dtheta (elastic tensions)
  Eigen::VectorXd sigma;               ///< reference distance from the axis
  Eigen::VectorXd sigma_t;             ///< reference d sigma / dtheta (pole limit of lambda_phi)
  Eigen::VectorXd kappa_s, kappa_phi;  ///< reference curvatures of the bending law
};

/// Everything the force balance produces at the markers.
struct MembraneLoads {
  Eigen::VectorXd lambda_s, lambda_phi;  ///< principal stretches
  Eigen::VectorXd tau_s, tau_phi;        ///< principal in-plane tensions
  Eigen::VectorXd m_s, m_phi;            ///< principal bending moments
  Eigen::VectorXd q;                     ///< transverse shear tension, eq. (3.15)
  Eigen::VectorXd df_n, df_t;            ///< normal and tangential (along t_s) traction jump, eq. (3.14)
  Eigen::VectorXd df_x, df_sigma;        ///< Cartesian components of Delta f
};

MembraneLoads membrane_loads(const NodeOperators& ops, const MeridianGeometry& g, const MembraneReference& ref,
                             const MembraneLaw& membrane, const BendingLaw& bending);

}  // namespace bendcap::axisym
