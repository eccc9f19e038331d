#include "threed/boundary_integral.hpp"

#include <gtest/gtest.h>

#include "threed/tests/observed_order.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>


namespace bendcap::threed {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadius = 1.5;  // sphere radius: the identities scale with it (S ~ a, A ~ a^0)

// Level-3 tolerances, relative to the size of the exact value, each about twice the error
// measured on the sphere (errors fall like h^3.7 to h^4 for the single layer and the radial
// field, h^3 for the direct principal value; BoundaryIntegralSlow fits the orders):
// The quadrature is converged to far below these (the default 6 polar points vs 16 change the single
// and double layers by 4e-7 relative on the 1:2:3 ellipsoid): what remains is the error of the
// quadratic surface and densities.
// int G dS = (16 pi a / 3) I: max error 4.4e-5 of 16 pi a / 3.
constexpr double kStokesletAreaTol = 1e-4;
// int G . n dS = 0: max error 7.3e-6 of 16 pi a / 3.
constexpr double kUniformTensionTol = 2e-5;
// A x = +4 pi x on a sphere: max error 1.0e-4 of 4 pi a.
constexpr double kRadialFieldTol = 2.5e-4;
// PV int K dS = -4 pi I computed directly: the discrete surface is only C0 at the nodes, and the
// kinks change the solid angle seen from a node. Max error 2.4e-3 of 4 pi on the sphere,
// 3.8e-3 on the 1:2:3 ellipsoid.
constexpr double kPrincipalValueTol = 8e-3;
// Identities that hold to rounding: A u for rigid motions (see the test).
constexpr double kRoundingTol = 1e-12;

TriangleMesh sphere_mesh(int level, double radius) {
  TriangleMesh mesh = unit_sphere_mesh(level);
  mesh.nodes *= radius;
  return mesh;
}

TriangleMesh ellipsoid_mesh(int level) {
  ShapeParams shape;
  shape.kind = ShapeKind::spheroid;
  shape.axes = {1.0, 2.0, 3.0};
  return capsule_mesh(shape, level);
}

/// max over nodes and components of |int G_ij dS - (16 pi a / 3) delta_ij|, relative to 16 pi a / 3.
double stokeslet_area_error(int level) {
  const TriangleMesh mesh = sphere_mesh(level, kRadius);
  const BoundaryIntegral integral(mesh);
  const double exact = 16.0 * kPi * kRadius / 3.0;
  double error = 0.0;
  for (int j = 0; j < 3; ++j) {
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, mesh.node_count());
    f.row(j).setOnes();
    Eigen::Matrix3Xd S = integral.single_layer(mesh.nodes, f);
    S.row(j).array() -= exact;
    error = std::max(error, S.cwiseAbs().maxCoeff() / exact);
  }
  return error;
}

/// max |int G . n dS| for f = n (the radial unit vector at the nodes), relative to 16 pi a / 3.
double uniform_tension_error(int level) {
  const TriangleMesh mesh = sphere_mesh(level, kRadius);
  const Eigen::Matrix3Xd normals = mesh.nodes.colwise().normalized();
  const Eigen::Matrix3Xd S = BoundaryIntegral(mesh).single_layer(mesh.nodes, normals);
  return S.cwiseAbs().maxCoeff() / (16.0 * kPi * kRadius / 3.0);
}

/// max over nodes of |PV int K dS + 4 pi I| (entrywise), relative to 4 pi.
double principal_value_error(const TriangleMesh& mesh) {
  const Eigen::Matrix3Xd pv = BoundaryIntegral(mesh).stresslet_principal_value(mesh.nodes);
  double error = 0.0;
  for (int i = 0; i < mesh.node_count(); ++i)
    error = std::max(error, (pv.block<3, 3>(0, 3 * i) + 4.0 * kPi * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff());
  return error / (4.0 * kPi);
}

/// max |(A x)_i - 4 pi x_i| on the sphere, relative to 4 pi a. On a sphere centred at 0 with x_i
/// on it, d . n = r^2 / (2a), so K d = -3 d / (a r) and int K d dS = 8 pi x_i; the identity gives
/// A x = 8 pi x - 4 pi x = +4 pi x (the radial expansion mode, eigenvalue +4 pi; rigid motions -4 pi).
double radial_field_error(int level) {
  const TriangleMesh mesh = sphere_mesh(level, kRadius);
  const Eigen::Matrix3Xd Ax = BoundaryIntegral(mesh).double_layer(mesh.nodes, mesh.nodes);
  return (Ax - 4.0 * kPi * mesh.nodes).cwiseAbs().maxCoeff() / (4.0 * kPi * kRadius);
}


TEST(SingleLayer, StokesletIntegratesToSixteenPiAOverThreeOnASphere) {
  EXPECT_LT(stokeslet_area_error(3), kStokesletAreaTol);
}

TEST(SingleLayer, UniformTensionOnASphereGivesNoVelocity) {
  // Delta f = n: int G . n dS = 0 (the Stokeslet is divergence-free), so a uniformly tense sphere does not move.
  EXPECT_LT(uniform_tension_error(3), kUniformTensionTol);
}

TEST(DoubleLayer, StressletPrincipalValueIsMinusFourPiOnASphereAndAnEllipsoid) {
  // The sign check of T = -6 d d d / r^5 with d = x - x0 and the outward normal.
  EXPECT_LT(principal_value_error(sphere_mesh(3, kRadius)), kPrincipalValueTol);
  EXPECT_LT(principal_value_error(ellipsoid_mesh(3)), kPrincipalValueTol);
}

TEST(DoubleLayer, MapsTheRadialFieldToPlusFourPiTimesItselfOnASphere) {
  EXPECT_LT(radial_field_error(3), kRadialFieldTol);
}

TEST(DoubleLayer, MapsRigidBodyMotionsToMinusFourPiTimesThemselves) {
  // Translations: exact by the subtraction of u(x_i). Rotations u = Omega x x: also exact, for a
  // reason worth a test: u - u(x_i) = Omega x d and K (Omega x d) = -6 d (d . Omega x d)(d . n) / r^5
  // = 0 pointwise, provided u is interpolated with the position's shape functions (then
  // sum_k N_k Omega x x_k = Omega x x(xi, eta) exactly). This checks the kernel's structure, the
  // interpolation and the correction bookkeeping, not the quadrature (the radial-field test does that).
  const TriangleMesh mesh = ellipsoid_mesh(2);
  const int n = mesh.node_count();
  const BoundaryIntegral integral(mesh);
  const LayerPotentials layers = integral.at(mesh.nodes);
  const Eigen::Vector3d centre(0.3, -0.2, 0.1);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Matrix3Xd translation = Eigen::Vector3d::Unit(axis).replicate(1, n);
    Eigen::Matrix3Xd rotation(3, n);
    for (int i = 0; i < n; ++i) rotation.col(i) = Eigen::Vector3d::Unit(axis).cross(mesh.nodes.col(i) - centre);
    for (const Eigen::Matrix3Xd& u : {translation, rotation}) {
      const Eigen::Matrix3Xd residual = layers.double_layer(u) + 4.0 * kPi * u;
      EXPECT_LT(residual.cwiseAbs().maxCoeff(), kRoundingTol * 4.0 * kPi * u.cwiseAbs().maxCoeff()) << "axis " << axis;
    }
  }
}

/// A smooth density on the surface (not a rigid or constant field).
Eigen::Matrix3Xd smooth_density(const Eigen::Matrix3Xd& nodes) {
  Eigen::Matrix3Xd f(3, nodes.cols());
  for (Eigen::Index i = 0; i < nodes.cols(); ++i) {
    const Eigen::Vector3d x = nodes.col(i);
    f.col(i) = Eigen::Vector3d(1.0 + x(1) * x(2), std::cos(x(0)), x(0) - 0.5 * x(2) * x(2));
  }
  return f;
}

// A regular rule of degree 8 (25 points, padded to 32 on the subdivision pieces: four blocks a
// piece) against the default degree 5 (7 points, one block): the same integrals to the quadrature
// error of the near-singular elements (measured 3.3e-7 relative on the 1:2:3 ellipsoid, level 2).
constexpr double kRuleOrderTol = 1e-5;
TEST(SingleLayer, AHigherOrderRuleGivesTheSameIntegralsToQuadratureAccuracy) {
  const TriangleMesh mesh = ellipsoid_mesh(2);
  const Eigen::Matrix3Xd f = smooth_density(mesh.nodes);
  const Eigen::Matrix3Xd S5 = BoundaryIntegral(mesh, 5).single_layer(mesh.nodes, f);
  const Eigen::Matrix3Xd S8 = BoundaryIntegral(mesh, 8).single_layer(mesh.nodes, f);
  const double difference = (S8 - S5).cwiseAbs().maxCoeff() / S5.cwiseAbs().maxCoeff();
  std::cout << "[ rules    ] degree 8 vs 5: " << difference << " (relative)\n";
  EXPECT_LT(difference, kRuleOrderTol);
}

// The quadrature layout (threed/boundary_integral.hpp, LayerPotentials::update) kept for a moved state.

/// The 1:2:3 ellipsoid at level 3, turned by a large rotation and moved, then stretched along
/// (1, 1, 0) by `stretch` (relative).
Eigen::Matrix3Xd moved_ellipsoid(const Eigen::Matrix3Xd& nodes, double stretch) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -1.0).normalized()).toRotationMatrix();
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const Eigen::Matrix3d strain = Eigen::Matrix3d::Identity() + stretch * axis * axis.transpose();
  return (strain * turn * nodes).colwise() + Eigen::Vector3d(0.3, -2.0, 5.0);
}

/// The layout of the 1:2:3 ellipsoid at level 3 updated to moved_ellipsoid(stretch): how many
/// layouts it then has built, and how far its single and double layers of smooth_density lie from
/// those of a new layout (max entry, relative to the largest).
struct LayoutComparison {
  long layouts_built;
  double single_layer_difference, double_layer_difference;
};
LayoutComparison moved_against_new_layout(double stretch) {
  const TriangleMesh mesh = ellipsoid_mesh(3);
  const BoundaryIntegral integral(mesh);
  LayerPotentials layers = integral.at(mesh.nodes);
  const Eigen::Matrix3Xd moved = moved_ellipsoid(mesh.nodes, stretch);
  layers.update(moved);
  const Eigen::Matrix3Xd f = smooth_density(moved);
  const auto difference = [](const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
  };
  return {layers.layouts_built(), difference(layers.single_layer(f), integral.single_layer(moved, f)),
          difference(layers.double_layer(f), integral.double_layer(moved, f))};
}

// A rigid motion keeps every distance: the layout is kept, and the moved quadrature is the one a
// new layout gives (to rounding: the near/far decisions are rotation invariant).
TEST(QuadratureLayout, IsKeptUnderARigidMotionAndGivesTheNewStatesIntegrals) {
  const LayoutComparison c = moved_against_new_layout(0.0);
  EXPECT_EQ(c.layouts_built, 1);
  EXPECT_LT(c.single_layer_difference, kRoundingTol);
  EXPECT_LT(c.double_layer_difference, kRoundingTol);
}

// A 3 % stretch (within kLayoutStrain = 5 %) keeps the layout; its integrals then differ from a new
// layout's by far less than the discretization error (kStokesletAreaTol): measured 3.7e-8 relative.
constexpr double kMovedLayoutTol = 1e-6;
TEST(QuadratureLayout, IsKeptUnderASmallStrainToWellWithinTheQuadratureError) {
  const LayoutComparison c = moved_against_new_layout(0.03);
  ASSERT_EQ(c.layouts_built, 1);
  std::cout << "[ layout   ] 3 % stretch: moved layout vs new layout " << c.single_layer_difference
            << " (single layer), " << c.double_layer_difference << " (double layer), relative\n";
  EXPECT_LT(c.single_layer_difference, kMovedLayoutTol);
  EXPECT_GT(c.single_layer_difference, 0.0);  // the layout was moved, not rebuilt
  EXPECT_LT(c.double_layer_difference, kMovedLayoutTol);
}

// A 10 % stretch does not fit: a new layout, the same integrals as a new LayerPotentials; and a
// state evaluated twice leaves the layout as once.
TEST(QuadratureLayout, IsRebuiltForALargeStrainAndAgainEvaluationChangesNothing) {
  const TriangleMesh mesh = ellipsoid_mesh(2);
  const BoundaryIntegral integral(mesh);
  LayerPotentials layers = integral.at(mesh.nodes);
  const Eigen::Matrix3Xd moved = moved_ellipsoid(mesh.nodes, 0.10);
  layers.update(moved);
  EXPECT_EQ(layers.layouts_built(), 2);
  EXPECT_EQ(layers.layout_nodes(), moved);
  const Eigen::Matrix3Xd f = smooth_density(moved);
  const Eigen::Matrix3Xd S = layers.single_layer(f);
  EXPECT_EQ(S, integral.single_layer(moved, f));  // ==: the same layout, bit for bit
  layers.update(moved);
  EXPECT_EQ(layers.layouts_built(), 2);
  EXPECT_EQ(layers.single_layer(f), S);
}

/// Two unit spheres at level 2, one mesh: the second's nodes follow the first's, shifted by `gap`
/// + 2 along x (surfaces `gap` apart).
TriangleMesh two_spheres(double gap) {
  const TriangleMesh one = unit_sphere_mesh(2);
  const int n = one.node_count();
  TriangleMesh two;
  two.nodes.resize(3, 2 * n);
  two.nodes << one.nodes, one.nodes.colwise() + Eigen::Vector3d(2.0 + gap, 0.0, 0.0);
  two.elements = one.elements;
  for (std::array<int, 6> element : one.elements) {
    for (int& node : element) node += n;
    two.elements.push_back(element);
  }
  return two;
}

// The second sphere moved rigidly toward the first changes no element and no distance to a near
// target: only the far test sees it. At a gap of 1.5 every target of one sphere is far from every
// element of the other (a level-2 element is ~0.45 across, its reach ~2.6 times that); at 0.3 the
// facing elements have new near targets, so the layout must be built again, and its integrals are
// those of a new layout, bit for bit. A 0.1 approach from 1.6 keeps it.
TEST(QuadratureLayout, IsRebuiltWhenAnotherPartOfTheSurfaceComesNear) {
  const TriangleMesh apart = two_spheres(1.6);
  const BoundaryIntegral integral(apart);
  LayerPotentials layers = integral.at(apart.nodes);
  const Eigen::Matrix3Xd closer = two_spheres(1.5).nodes, near = two_spheres(0.3).nodes;
  layers.update(closer);
  EXPECT_EQ(layers.layouts_built(), 1);
  layers.update(near);
  EXPECT_EQ(layers.layouts_built(), 2);
  const Eigen::Matrix3Xd f = smooth_density(near);
  EXPECT_EQ(layers.single_layer(f), integral.single_layer(near, f));
}

// Two spheres 0.1 apart have near targets across the gap. Both moved by one rigid motion, the
// layout is kept (the check's sure pass: no relative displacement); the second sphere moved 0.02
// farther away changes no element and brings no target nearer, but changes the distance of the
// facing near targets by up to 20 %: the check node by node sees it and the layout is built again.
TEST(QuadratureLayout, IsRebuiltWhenANearTargetMovesAwayFromItsElement) {
  const TriangleMesh near = two_spheres(0.1);
  const BoundaryIntegral integral(near);
  LayerPotentials layers = integral.at(near.nodes);
  layers.update(near.nodes.colwise() + Eigen::Vector3d(0.3, -0.2, 0.1));
  EXPECT_EQ(layers.layouts_built(), 1);
  const Eigen::Matrix3Xd apart = two_spheres(0.12).nodes;
  layers.update(apart);
  EXPECT_EQ(layers.layouts_built(), 2);
  const Eigen::Matrix3Xd f = smooth_density(apart);
  EXPECT_EQ(layers.single_layer(f), integral.single_layer(apart, f));
}

TEST(BoundaryIntegralSlow, IdentityErrorsConvergeAtTheExpectedOrders) {
  // Measured orders (levels 2..4): int G dS 3.9, G . n 3.7, radial field 3.8, direct PV 2.9 on
  // the sphere and 2.7 on the 1:2:3 ellipsoid.
  constexpr double kMinSingleLayerOrder = 3.3, kMinRadialOrder = 3.3, kMinPrincipalValueOrder = 2.3;
  const std::vector<int> levels = {2, 3, 4};
  std::vector<double> area, tension, radial, pv, pv_ellipsoid;
  for (int level : levels) {
    area.push_back(stokeslet_area_error(level));
    tension.push_back(uniform_tension_error(level));
    radial.push_back(radial_field_error(level));
    pv.push_back(principal_value_error(sphere_mesh(level, kRadius)));
    pv_ellipsoid.push_back(principal_value_error(ellipsoid_mesh(level)));
    std::cout << "[ errors   ] level " << level << ": int G " << area.back() << ", G.n " << tension.back()
              << ", radial " << radial.back() << ", PV sphere " << pv.back() << ", PV ellipsoid "
              << pv_ellipsoid.back() << " (relative)\n";
  }
  EXPECT_GT(observed_order(levels, area), kMinSingleLayerOrder);
  EXPECT_GT(observed_order(levels, tension), kMinSingleLayerOrder);
  EXPECT_GT(observed_order(levels, radial), kMinRadialOrder);
  EXPECT_GT(observed_order(levels, pv), kMinPrincipalValueOrder);
  EXPECT_GT(observed_order(levels, pv_ellipsoid), kMinPrincipalValueOrder);
}

}  // namespace
}  // namespace bendcap::threed
