// Membrane and bending laws (eqs. 4.3-4.8 of [Pozrikidis2001]).

#include <gtest/gtest.h>

#include <cmath>

#include "common/bending_laws.hpp"
#include "common/membrane_laws.hpp"

namespace bendcap {
namespace {

MembraneLaw law(MembraneLawKind kind) { return MembraneLaw{kind, 3.0, 1.0, 0.0}; }

TEST(MembraneLaws, UnstretchedMembraneCarriesNoTension) {
  for (MembraneLawKind kind : {MembraneLawKind::pozrikidis2001, MembraneLawKind::neo_hookean, MembraneLawKind::skalak}) {
    const auto tau = law(kind).principal_tensions(1.0, 1.0);
    EXPECT_NEAR(tau[0], 0.0, 1e-15);
    EXPECT_NEAR(tau[1], 0.0, 1e-15);
  }
}

// Small strains: tau_1 = (E_s / 3)(4 e_1 + 2 e_2) for every law (Skalak with C = 1).
TEST(MembraneLaws, AllLawsShareTheSmallStrainLimit) {
  const double e1 = 1e-6, e2 = -4e-7;
  for (MembraneLawKind kind : {MembraneLawKind::pozrikidis2001, MembraneLawKind::neo_hookean, MembraneLawKind::skalak}) {
    const auto tau = law(kind).principal_tensions(1.0 + e1, 1.0 + e2);
    EXPECT_NEAR(tau[0], 4.0 * e1 + 2.0 * e2, 1e-11);  // E_s / 3 = 1
    EXPECT_NEAR(tau[1], 4.0 * e2 + 2.0 * e1, 1e-11);
  }
}

// Eq. (4.3) with W of (4.5): tau_i = (1/J)(dW/dL1 + dW/dL2 lambda_i^2) checked against a finite
// difference of W; i.e. the tensor coefficients are the energy's derivatives.
TEST(MembraneLaws, Pozrikidis2001TensionsDeriveFromTheEnergy) {
  const double Es = 3.0;
  auto W = [&](double L1, double L2) { return Es / 3.0 * (-L1 + L2 + L1 * L1); };
  const double l1 = 1.3, l2 = 0.9;
  const double L1 = std::log(l1 * l2), L2 = 0.5 * (l1 * l1 + l2 * l2) - 1.0, h = 1e-6;
  const double W1 = (W(L1 + h, L2) - W(L1 - h, L2)) / (2 * h), W2 = (W(L1, L2 + h) - W(L1, L2 - h)) / (2 * h);
  const auto tau = law(MembraneLawKind::pozrikidis2001).principal_tensions(l1, l2);
  EXPECT_NEAR(tau[0], (W1 + W2 * l1 * l1) / (l1 * l2), 1e-8);
  EXPECT_NEAR(tau[1], (W1 + W2 * l2 * l2) / (l1 * l2), 1e-8);
}

// The Skalak coefficients come from Cayley-Hamilton: compare with the law's principal form
// tau_1 = (G_s / J)[lambda_1^2 (lambda_1^2 - 1) + C J^2 (J^2 - 1)].
TEST(MembraneLaws, SkalakTensorFormMatchesPrincipalForm) {
  const MembraneLaw skalak{MembraneLawKind::skalak, 3.0, 2.5, 0.0};
  const double l1 = 1.4, l2 = 0.8, J = l1 * l2;
  const auto tau = skalak.principal_tensions(l1, l2);
  EXPECT_NEAR(tau[0], (l1 * l1 * (l1 * l1 - 1.0) + 2.5 * J * J * (J * J - 1.0)) / J, 1e-13);
  EXPECT_NEAR(tau[1], (l2 * l2 * (l2 * l2 - 1.0) + 2.5 * J * J * (J * J - 1.0)) / J, 1e-13);
}

TEST(MembraneLaws, SurfaceTensionIsIsotropicAndAdds) {
  const MembraneLaw drop{MembraneLawKind::none, 0.0, 1.0, 0.7};
  const auto tau = drop.principal_tensions(1.2, 0.9);
  EXPECT_DOUBLE_EQ(tau[0], 0.7);
  EXPECT_DOUBLE_EQ(tau[1], 0.7);
  const MembraneLaw both{MembraneLawKind::neo_hookean, 3.0, 1.0, 0.7};
  EXPECT_NEAR(both.principal_tensions(1.2, 0.9)[0], law(MembraneLawKind::neo_hookean).principal_tensions(1.2, 0.9)[0] + 0.7, 1e-14);
}

TEST(BendingLaws, ReducedZardaEqualsCartesianForUniformReference) {
  const BendingLaw cartesian{BendingLawKind::cartesian, 2.0, 0.0};
  const BendingLaw reduced{BendingLawKind::zarda_reduced, 2.0, 0.0};
  const auto a = cartesian.principal_moments(1.3, 0.7, 1.2, 0.9, 0.5, 0.5);
  const auto b = reduced.principal_moments(1.3, 0.7, 1.2, 0.9, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(a[0], b[0]);
  EXPECT_DOUBLE_EQ(a[1], b[1]);
  EXPECT_DOUBLE_EQ(a[0], 2.0 * (1.3 - 0.5));
}

// Eqs. (4.7)-(4.8): an expanding sphere (lambda_s = lambda_phi = c, kappa = kappa_R / c) carries no
// moments under the full Zarda law, whereas the reduced form sees the curvature change.
TEST(BendingLaws, ZardaIgnoresShapePreservingExpansion) {
  const BendingLaw zarda{BendingLawKind::zarda, 1.0, 0.3};
  const double c = 1.25, kappa_ref = 1.0;
  const auto m = zarda.principal_moments(kappa_ref / c, kappa_ref / c, c, c, kappa_ref, kappa_ref);
  EXPECT_NEAR(m[0], 0.0, 1e-15);
  EXPECT_NEAR(m[1], 0.0, 1e-15);
  const BendingLaw reduced{BendingLawKind::zarda_reduced, 1.0, 0.0};
  EXPECT_LT(reduced.principal_moments(kappa_ref / c, kappa_ref / c, c, c, kappa_ref, kappa_ref)[0], -0.1);
  // With Poisson coupling: m_s = kappa_B / lambda_phi (K_s + nu K_phi).
  const auto mz = zarda.principal_moments(1.5, 0.5, 1.1, 0.8, 0.2, 0.1);
  const double Ks = 1.1 * 1.5 - 0.2, Kp = 0.8 * 0.5 - 0.1;
  EXPECT_NEAR(mz[0], (Ks + 0.3 * Kp) / 0.8, 1e-14);
  EXPECT_NEAR(mz[1], (Kp + 0.3 * Ks) / 1.1, 1e-14);
}

TEST(BendingLaws, CartesianTensorIsKappaBTimesBMinusReference) {
  const BendingLaw cartesian{BendingLawKind::cartesian, 2.0, 0.0};
  Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
  P(2, 2) = 0.0;
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  B(0, 0) = 1.0, B(1, 1) = 3.0;
  const Eigen::Matrix3d m = cartesian.moment_tensor(B, P, 0.5);
  EXPECT_DOUBLE_EQ(m(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(m(1, 1), 5.0);
  EXPECT_DOUBLE_EQ(m(2, 2), 0.0);
}

}  // namespace
}  // namespace bendcap
