#pragma once
// The spectral membrane mechanics on the nodes of a mesh: each node carries a fixed material
// label s_i, a point of the unit sphere (its place on the subdivided octahedron); the surface is
// the series x(s) = sum_k a_k Y_k(s) of degree L fitted to the nodes by least squares (the basis
// kept at one node per orbit of the labels' reflection symmetry, threed/octant_basis.hpp), and its
// loads are those of threed/series_mechanics.hpp (curvature (3.7),
// moments (4.6), transverse shear (3.10), tensions (4.3)-(4.5), traction jump (3.9) of
// [Pozrikidis2001] in Galerkin form). Delta f at the nodes is the series of Delta f h over the
// series of h = dA / dOmega. Nothing above degree L carries a load: the mesh-scale modes that the
// node-wise derivatives of the paper's scheme make grow have no part in it.

#include <Eigen/Core>

#include "common/bending_laws.hpp"
#include "common/membrane_laws.hpp"
#include "threed/membrane_mechanics.hpp"
#include "threed/octant_basis.hpp"
#include "threed/series_mechanics.hpp"

namespace bendcap::threed {

class SpectralMechanics {
 public:
  /// What loads() fills: the traction jump and the normals only (what a time step needs), or also
  /// B, kappa_m, m, q, tau and the principal tensions (snapshots).
  enum class Fields { traction, all };

  /// material [3 x n]: the unit-sphere label of each node; reference [3 x n]: the stress-free node
  /// positions; degree L of the series; kappa_m_reference of the bending law (4.6).
  SpectralMechanics(const Eigen::Matrix3Xd& material, const Eigen::Matrix3Xd& reference, int degree,
                    double kappa_m_reference);

  /// The degree used when none is given: the largest L with (L + 1)^2 <= n / 2, so that the least
  /// squares fit has about two nodes per coefficient (L = 10, 21, 44 at levels 2, 3, 4).
  static int default_degree(int node_count);

  int degree() const { return series_.degree(); }
  const SphericalHarmonics& harmonics() const { return series_.harmonics(); }
  /// The mechanics on the coefficients.
  const SeriesMechanics& series() const { return series_; }

  /// The least-squares coefficients [size x 3] of the series through the nodes [3 x n].
  Eigen::MatrixXd fit(const Eigen::Matrix3Xd& nodes) const;
  /// The series of coefficients [size x k] at the nodes: [n x k].
  Eigen::MatrixXd at_nodes(const Eigen::MatrixXd& coefficients) const;

  /// The loads at the nodes of the state `nodes` [3 x n]: Delta f as above; the normal (and with
  /// Fields::all B, kappa_m, m, q and tau) are the grid fields projected onto degree L and
  /// evaluated at the nodes. With Fields::traction the other members are left empty.
  MembraneLoads loads(const Eigen::Matrix3Xd& nodes, const MembraneLaw& membrane, const BendingLaw& bending,
                      Fields fields = Fields::all) const;

 private:
  OctantBasis basis_;       // Y_k at the material labels, and their least-squares fit
  SeriesMechanics series_;  // on the series fitted to the reference nodes
};

}  // namespace bendcap::threed
