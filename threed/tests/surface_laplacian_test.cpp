// The cotangent Laplace-Beltrami operator on the six-node mesh against exact values on the
// sphere: constants are in its null space, Delta_s x = -2 x / a^2 (the mean-curvature vector) and
// the surface harmonic Y_2 = x y is an eigenfunction with eigenvalue -l (l + 1) / a^2 = -6 / a^2.

#include "threed/surface_laplacian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

namespace bendcap::threed {
namespace {

struct LaplacianErrors {
  double constant;  ///< max |Delta_s 1|
  double position;  ///< max |Delta_s x + 2 x / a^2| relative to 2 / a
  double harmonic;  ///< Y_2 = x y: mass-weighted rms of Delta_s Y + 6 Y / a^2, relative to that of 6 Y / a^2
};

LaplacianErrors sphere_errors(int level, double a) {
  const TriangleMesh mesh = unit_sphere_mesh(level);
  const Eigen::Matrix3Xd nodes = a * mesh.nodes;
  const int n = mesh.node_count();
  Eigen::MatrixXd fields(5, n);
  fields.row(0).setOnes();
  fields.middleRows(1, 3) = nodes;
  fields.row(4) = (nodes.row(0).array() * nodes.row(1).array()).matrix();
  const Eigen::MatrixXd lap = laplace_beltrami(mesh, nodes, fields);
  // Mass-weighted norm, each node weighed by the number of elements around it (about its area).
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) w(i) = static_cast<double>(mesh.node_elements[i].size());
  const Eigen::RowVectorXd e = lap.row(4) + 6.0 / (a * a) * fields.row(4);
  const Eigen::RowVectorXd exact = 6.0 / (a * a) * fields.row(4);
  return {lap.row(0).cwiseAbs().maxCoeff(), (lap.middleRows(1, 3) + 2.0 / (a * a) * nodes).cwiseAbs().maxCoeff() * a / 2.0,
          std::sqrt((e.array().square() * w.transpose().array()).sum() / (exact.array().square() * w.transpose().array()).sum())};
}

TEST(SurfaceLaplacian, ConstantsAreInTheNullSpace) {
  EXPECT_LT(sphere_errors(2, 1.7).constant, 1e-11);  // sums of f_j - f_i: zero up to rounding
}

// Measured: max position error 2.1e-2, 1.0e-2, 5.1e-3; rms Y_2 error 3.1e-2, 1.5e-2, 7.1e-3 (both
// first order: the cotangent formula is exact for linear fields on each flat triangle, and the
// flat triangles stand a distance O(h^2) off the sphere). The quadratic elements' own Galerkin
// operator, used before, had 6.0e-2, 3.0e-2, 1.2e-2 for Y_2.
TEST(SurfaceLaplacian, SphereValuesConvergeAtFirstOrder) {
  const LaplacianErrors e2 = sphere_errors(2, 1.7), e3 = sphere_errors(3, 1.7), e4 = sphere_errors(4, 1.7);
  std::printf("    max position error: %.2e %.2e %.2e; rms Y_2 error: %.2e %.2e %.2e (levels 2-4)\n", e2.position,
              e3.position, e4.position, e2.harmonic, e3.harmonic, e4.harmonic);
  constexpr double kFirstOrder = 0.9;  // measured orders 1.0 and 1.1
  EXPECT_GT(std::log2(e3.position / e4.position), kFirstOrder);
  EXPECT_GT(std::log2(e3.harmonic / e4.harmonic), kFirstOrder);
  EXPECT_LT(e4.harmonic, 0.01);
}

// What the bending operator's stability rests on: A^{-1} L with L symmetric negative semidefinite
// and A positive diagonal is similar to a symmetric negative semidefinite matrix, so on any mesh
// its eigenvalues are real and <= 0. Checked on the 1:2:3 ellipsoid at level 2 (258 nodes), whose
// flat sub-triangles are of many shapes; rounding leaves |Im| and positive parts ~1e-13 of the
// spectral radius (measured 4e-14 and 0 against 313).
TEST(SurfaceLaplacian, HasARealNonPositiveSpectrumOnACurvedMesh) {
  ShapeParams shape;
  shape.kind = ShapeKind::spheroid;
  shape.axes = {1.0, 2.0, 3.0};
  const TriangleMesh mesh = capsule_mesh(shape, 2);
  const int n = mesh.node_count();
  const Eigen::MatrixXd lap = laplace_beltrami(mesh, mesh.nodes, Eigen::MatrixXd::Identity(n, n));
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(lap, false).eigenvalues();
  const double radius = ev.cwiseAbs().maxCoeff();
  std::printf("    spectral radius %.3e, largest real part %.2e, largest |imaginary part| %.2e\n", radius,
              ev.real().maxCoeff(), ev.imag().cwiseAbs().maxCoeff());
  EXPECT_LT(ev.real().maxCoeff(), 1e-10 * radius);
  EXPECT_LT(ev.imag().cwiseAbs().maxCoeff(), 1e-10 * radius);
}

}  // namespace
}  // namespace bendcap::threed
