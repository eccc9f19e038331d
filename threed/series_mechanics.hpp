#pragma once
// The membrane mechanics of [Pozrikidis2001] on a spherical-harmonic series of the surface in
// material coordinates, from the series' coefficients to the series of the load, after Zhao,
// Isfahani, Olson & Freund (2010, J. Comput. Phys. 229). The surface is x(s) = sum_k a_k Y_k(s)
// of degree L; on the Gauss grid of threed/spherical_harmonics.hpp, with the derivatives of the
// series:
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
//    h = dA / dOmega.
// Nothing above degree L carries a load, and the projection is dealiased (3/2 rule).
// threed/spectral_mechanics.hpp puts this on the nodes of a mesh; the implicit step's
// preconditioner (threed/stiffness_multigrid.hpp) uses it on the coefficients alone.

#include <Eigen/Core>

#include "common/bending_laws.hpp"
#include "common/membrane_laws.hpp"
#include "threed/spherical_harmonics.hpp"

namespace bendcap::threed {

class SeriesMechanics {
 public:
  /// What series() returns besides the load: nothing (the implicit step's products), the normal
  /// and h (what a time step needs at the nodes), or also B, q and tau (snapshots).
  enum class Fields { load, traction, all };
  /// The columns of the grid fields in series(): n (0-2), h = dA/dOmega (3), B (4-12, row-major),
  /// q (13-15), tau (16-24, row-major).
  static constexpr int kNormal = 0, kArea = 3, kB = 4, kQ = 13, kTau = 16;
  /// How many field columns series() returns before the load's three: 0, 4 or 25.
  static int field_columns(Fields fields);
  /// The 3 x 3 tensor stored row-major in columns column .. column + 8 of row `row` of M (B, tau).
  static Eigen::Matrix3d tensor_at(const Eigen::MatrixXd& M, int row, int column);

  /// reference [(L + 1)^2 x 3]: the series of the stress-free surface, degree L = `degree`;
  /// kappa_m_reference of the bending law (4.6).
  SeriesMechanics(const Eigen::MatrixXd& reference, int degree, double kappa_m_reference);

  int degree() const { return harmonics_.degree(); }
  int size() const { return harmonics_.size(); }
  const SphericalHarmonics& harmonics() const { return harmonics_; }
  double kappa_m_reference() const { return kappa_m_reference_; }

  /// The same mechanics on the series truncated to degree `degree` (<= L): the reference's
  /// coefficients of higher degree dropped (in orthonormal harmonics, the L2 projection).
  SeriesMechanics truncated(int degree) const;

  /// For the surface of coefficients a [(L + 1)^2 x 3]: [(L + 1)^2 x (field_columns + 3)], the
  /// series of the grid fields above, then that of Delta f h (3.9).
  Eigen::MatrixXd series(const Eigen::MatrixXd& a, const MembraneLaw& membrane, const BendingLaw& bending,
                         Fields fields) const;

 private:
  SphericalHarmonics harmonics_;
  SphericalHarmonics curvature_harmonics_;    // degree 3L/2 on harmonics_'s grid: the series of 2 kappa_m
  Eigen::MatrixXd reference_;                 // [size x 3]: the stress-free series
  Eigen::MatrixXd reference_inverse_metric_;  // [grid x 3]: G^tt, G^tp, G^pp of the reference series
  Eigen::VectorXd reference_area_;            // [grid]: sqrt(det G)
  double kappa_m_reference_;
};

}  // namespace bendcap::threed
