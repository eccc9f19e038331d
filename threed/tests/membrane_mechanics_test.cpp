// Curvature, moments and traction jump on the 3D mesh against exact surfaces (section 5 of
// [Pozrikidis2001]: the curvature tensor from (3.7), averaged over elements and symmetrised).

#include "threed/membrane_mechanics.hpp"
#include "threed/spectral_mechanics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

namespace bendcap::threed {
namespace {

// Largest error of the two tangential eigenvalues of B against exact principal curvatures
// (k1 >= k2) at every node of a 1:2:3 ellipsoid mesh (x^2/a^2 + y^2/b^2 + z^2/c^2 = 1).
// The node-wise scheme of the paper, or the spectral one at its default degree.
double ellipsoid_curvature_error(int level, bool spectral = false) {
  ShapeParams shape;
  shape.kind = ShapeKind::spheroid;
  shape.axes = {1.0, 2.0, 3.0};
  const TriangleMesh mesh = capsule_mesh(shape, level);
  const double s = 1.0 / std::cbrt(6.0), a = s, b = 2 * s, c = 3 * s;
  const BendingLaw bending{BendingLawKind::cartesian, 1.0, 0.0};
  const MembraneLoads L =
      spectral ? SpectralMechanics(unit_sphere_mesh(level).nodes, mesh.nodes,
                                   SpectralMechanics::default_degree(mesh.node_count()), 0.0)
                     .loads(mesh.nodes, MembraneLaw{}, bending)
               : membrane_loads(mesh, mesh.nodes, membrane_reference(mesh, mesh.nodes, 0.0), MembraneLaw{}, bending);
  double err = 0.0;
  for (int i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Vector3d p = mesh.nodes.col(i);
    const double h = std::sqrt(p(0) * p(0) / std::pow(a, 4) + p(1) * p(1) / std::pow(b, 4) + p(2) * p(2) / std::pow(c, 4));
    const double abc2 = a * a * b * b * c * c;
    const double mean = (a * a + b * b + c * c - p.squaredNorm()) / (2.0 * abc2 * h * h * h);
    const double gauss = 1.0 / (abc2 * std::pow(h, 4));
    const double root = std::sqrt(std::max(0.0, mean * mean - gauss));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(L.B[i]);
    // The tangential eigenvalues are the two largest (B is positive on this convex surface, 0 along n).
    const double k1 = eig.eigenvalues()(2), k2 = eig.eigenvalues()(1);
    err = std::max({err, std::abs(k1 - (mean + root)), std::abs(k2 - (mean - root))});
  }
  return err;
}

// The curvature error falls with level at a measured order. Measured max errors (the largest
// principal curvature is c/a^2 = 5.45, at the z tip, a valence-4 vertex of the octahedron):
// 0.39, 0.29, 0.099 at levels 2, 3, 4 (order 1.55 from 3 to 4); on the sphere the order is 2.
TEST(ThreedCurvature, EllipsoidPrincipalCurvaturesConvergeWithLevel) {
  const double e2 = ellipsoid_curvature_error(2), e3 = ellipsoid_curvature_error(3), e4 = ellipsoid_curvature_error(4);
  std::printf("    1:2:3 ellipsoid max curvature error: level 2 %.3e, 3 %.3e, 4 %.3e (order 3->4: %.2f)\n", e2, e3, e4,
              std::log2(e3 / e4));
  EXPECT_LT(e3, e2);
  EXPECT_GT(std::log2(e3 / e4), 1.2);
  EXPECT_LT(e4, 0.03 * 5.45);
}

// The spectral scheme converges faster than any power: the errors at levels 2, 3, 4 (degrees 10,
// 21, 44) fall by more than the nodal scheme's order 1.55 would give.
TEST(ThreedCurvature, SpectralEllipsoidCurvaturesConvergeFasterThanNodal) {
  const double e2 = ellipsoid_curvature_error(2, true), e3 = ellipsoid_curvature_error(3, true),
               e4 = ellipsoid_curvature_error(4, true);
  std::printf("    spectral, 1:2:3 ellipsoid max curvature error: level 2 %.3e, 3 %.3e, 4 %.3e\n", e2, e3, e4);
  EXPECT_LT(e3, 0.3 * e2);
  EXPECT_LT(e4, 0.1 * e3);
  EXPECT_LT(e3, ellipsoid_curvature_error(3));
}

TEST(ThreedCurvature, SphereHasIsotropicCurvatureAndNoTransverseShear) {
  ShapeParams shape;
  shape.kind = ShapeKind::sphere;
  shape.equivalent_radius = 2.0;
  const TriangleMesh mesh = capsule_mesh(shape, 3);
  const MembraneLaw tension{MembraneLawKind::none, 0.0, 1.0, 1.5};
  const MembraneLoads L = membrane_loads(mesh, mesh.nodes, membrane_reference(mesh, mesh.nodes, 0.0), tension,
                                         BendingLaw{BendingLawKind::cartesian, 1.0, 0.0});
  double curvature_err = 0.0, q_max = 0.0;
  for (int i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Vector3d n = mesh.nodes.col(i).normalized();
    curvature_err = std::max(curvature_err, (L.B[i] - (Eigen::Matrix3d::Identity() - n * n.transpose()) / 2.0).norm());
    q_max = std::max(q_max, L.q.col(i).norm());
  }
  // Element means (5.4) of Delta f against Laplace's 2 gamma kappa_m n (bending adds nothing).
  const Eigen::Matrix3Xd mean = element_mean_traction(mesh, mesh.nodes, L);
  double df_err = 0.0;
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Eigen::Vector3d centre = (mesh.nodes.col(mesh.elements[e][3]) + mesh.nodes.col(mesh.elements[e][4]) + mesh.nodes.col(mesh.elements[e][5])).normalized();
    df_err = std::max(df_err, (mean.col(e) - 1.5 * centre).norm());
  }
  // Measured at level 3: 2.3e-3 (B, order 2 in h), 1.3e-2 (q, order 1), 8.8e-2 (element-mean
  // Delta f: the bending part, q differentiated once more, dominates; 6 % of 2 gamma / a).
  std::printf("    sphere level 3: |B - P/a| %.2e, |q| %.2e, |mean df - 2 gamma/a n| %.2e\n", curvature_err, q_max, df_err);
  EXPECT_LT(curvature_err, 5e-3);
  EXPECT_LT(q_max, 2e-2);
  EXPECT_LT(df_err, 0.1 * 1.5);
}

// Elastic tensions: a sphere inflated by 10 % against its reference carries the isotropic
// tension of law (4.5) at stretch 1.1 in both directions.
TEST(ThreedTensions, InflatedSphereCarriesTheLawsIsotropicTension) {
  ShapeParams shape;
  shape.kind = ShapeKind::sphere;
  const TriangleMesh mesh = capsule_mesh(shape, 2);
  const MembraneLaw law{MembraneLawKind::pozrikidis2001, 3.0, 1.0, 0.0};
  const MembraneLoads L = membrane_loads(mesh, 1.1 * mesh.nodes, membrane_reference(mesh, mesh.nodes, 0.0), law,
                                         BendingLaw{BendingLawKind::cartesian, 0.0, 0.0});
  // Averaging over elements whose tangent planes differ by O(h^2) from the node's: measured 1.6e-4
  // relative at level 2.
  const double expected = law.principal_tensions(1.1, 1.1)[0];
  for (int i = 0; i < mesh.node_count(); ++i) {
    EXPECT_NEAR(L.principal_tensions(0, i) / expected, 1.0, 5e-4);
    EXPECT_NEAR(L.principal_tensions(1, i) / expected, 1.0, 5e-4);
  }
}

// Surface tension alone on a sphere: the element means (5.4) equal 2 gamma / a times the mean
// normal; on an ellipsoid the nodal (3.9) and element-mean (5.4) forms converge to each other.
TEST(ThreedTraction, ElementMeanFormAgreesWithNodalForm) {
  ShapeParams sphere;
  sphere.kind = ShapeKind::sphere;
  const MembraneLaw tension{MembraneLawKind::none, 0.0, 1.0, 1.0};
  const BendingLaw no_bending{BendingLawKind::cartesian, 0.0, 0.0};
  {
    const TriangleMesh mesh = capsule_mesh(sphere, 3);
    const MembraneLoads L = membrane_loads(mesh, mesh.nodes, membrane_reference(mesh, mesh.nodes, 0.0), tension, no_bending);
    const Eigen::Matrix3Xd mean = element_mean_traction(mesh, mesh.nodes, L);
    double err = 0.0;
    for (int e = 0; e < mesh.element_count(); ++e) {
      const Eigen::Vector3d centre = (mesh.nodes.col(mesh.elements[e][0]) + mesh.nodes.col(mesh.elements[e][1]) + mesh.nodes.col(mesh.elements[e][2])).normalized();
      err = std::max(err, (mean.col(e) - 2.0 * centre).norm());
    }
    std::printf("    sphere level 3, element-mean Delta f vs 2 gamma/a n: %.2e\n", err);
    EXPECT_LT(err, 0.01 * 2.0);  // measured 1.06e-2, 0.5 % of 2 gamma / a
  }
  ShapeParams ellipsoid;
  ellipsoid.kind = ShapeKind::spheroid;
  ellipsoid.axes = {1.0, 2.0, 3.0};
  double previous = 0.0;
  for (int level = 2; level <= 4; ++level) {
    const TriangleMesh mesh = capsule_mesh(ellipsoid, level);
    const MembraneLoads L = membrane_loads(mesh, mesh.nodes, membrane_reference(mesh, mesh.nodes, 0.0), tension, no_bending);
    const Eigen::Matrix3Xd mean = element_mean_traction(mesh, mesh.nodes, L);
    double gap = 0.0;
    for (int e = 0; e < mesh.element_count(); ++e) {
      Eigen::Vector3d nodal = Eigen::Vector3d::Zero();  // element mean of the quadratic interpolant: mid-edge nodes / 3 (vertex weights vanish)
      for (int l = 3; l < 6; ++l) nodal += L.df.col(mesh.elements[e][l]) / 3.0;
      gap = std::max(gap, (nodal - mean.col(e)).norm() / mean.col(e).norm());
    }
    std::printf("    ellipsoid level %d: max relative gap nodal vs element-mean %.3e\n", level, gap);
    if (level > 2) {
      EXPECT_LT(gap, previous) << "level " << level;
    }
    previous = gap;
  }
}

}  // namespace
}  // namespace bendcap::threed
