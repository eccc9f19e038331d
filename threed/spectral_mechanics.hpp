#pragma once
// The membrane mechanics of [Pozrikidis2001] (curvature (3.7), moments (4.6), transverse shear
// (3.10), tensions (4.3)-(4.5), traction jump (3.9)) on a spherical-harmonic representation of the
// surface in material coordinates, after Zhao, Isfahani, Olson & Freund (2010, J. Comput. Phys.
// 229). Each node carries a fixed material label s_i, a point of the unit sphere (its place on
// the subdivided octahedron); the surface is the series x(s) = sum_k a_k Y_k(s) of degree L
// fitted to the nodes by least squares, one fixed matrix per mesh. On the Gauss grid of
// threed/spherical_harmonics.hpp, with the derivatives of the series:
//  * metric g_ab = x_a . x_b, unit normal n = x_theta x x_phi / |.|, second fundamental form
//    b_ab = x_ab . n; B = -b_ab x^a x^b (3.7), 2 kappa_m = tr B (3.6);
//  * F^S = x_a X^a against the reference series X(s) (4.1), V^2 = G^ab x_a x_b (4.2) and
//    tau = a P + b V^2 (4.3) from the shared membrane laws;
//  * q = kappa_B grad_s(2 kappa_m): (3.10) with the moments (4.6) (uniform kappa_m^R) and
//    Codazzi's identity, 2 kappa_m projected onto degree 3L/2 on the same grid and differentiated
//    as a series. Not onto degree L: a tangential displacement of degree L moves 2 kappa_m by
//    t . grad(2 kappa_m), of degree above L where the curvature varies, and a projection that
//    cuts that part off makes the loads change under a mere reparametrisation; at a non-spherical
//    state that is a growing mode whose rate grows with L (docs/bending_stability.md);
//  * the traction jump (3.9) in Galerkin form: for every Y_k e_j,
//      int Delta f . Y_k e_j dA = int (tau + q n) : grad_s(Y_k e_j) dA
//    (the divergence theorem on the closed surface), which gives the series of Delta f h with
//    h = dA / dOmega; Delta f at the nodes is that series over the series of h.
// Nothing above degree L carries a load: the mesh-scale modes that the node-wise derivatives of
// the paper's scheme make grow have no part in it, and the projection is dealiased (3/2 rule).

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "common/bending_laws.hpp"
#include "common/membrane_laws.hpp"
#include "threed/membrane_mechanics.hpp"
#include "threed/spherical_harmonics.hpp"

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

  int degree() const { return harmonics_.degree(); }
  const SphericalHarmonics& harmonics() const { return harmonics_; }

  /// The least-squares coefficients [size x 3] of the series through the nodes [3 x n].
  Eigen::MatrixXd fit(const Eigen::Matrix3Xd& nodes) const;

  /// The loads at the nodes of the state `nodes` [3 x n]: Delta f as above; the normal (and with
  /// Fields::all B, kappa_m, m, q and tau) are the grid fields projected onto degree L and
  /// evaluated at the nodes. With Fields::traction the other members are left empty.
  MembraneLoads loads(const Eigen::Matrix3Xd& nodes, const MembraneLaw& membrane, const BendingLaw& bending,
                      Fields fields = Fields::all) const;

 private:
  SphericalHarmonics harmonics_;
  SphericalHarmonics curvature_harmonics_;  // degree 3L/2 on harmonics_'s grid: the series of 2 kappa_m
  Eigen::MatrixXd basis_;                 // [n x size]: Y_k at the material labels
  Eigen::LLT<Eigen::MatrixXd> gram_;      // of basis_^T basis_ (the least-squares normal equations)
  Eigen::MatrixXd reference_inverse_metric_;  // [grid x 3]: G^tt, G^tp, G^pp of the reference series
  Eigen::VectorXd reference_area_;            // [grid]: sqrt(det G)
  double kappa_m_reference_;
};

}  // namespace bendcap::threed
