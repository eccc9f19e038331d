#include "threed/mesh.hpp"

#include <gtest/gtest.h>

#include "threed/tests/observed_order.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <vector>

#include "threed/surface_geometry.hpp"

namespace bendcap::threed {
namespace {

constexpr double kPi = std::numbers::pi;
// Node positions and shape functions are exact to rounding.
constexpr double kRoundingTol = 1e-13;


ShapeParams spheroid(double a, double b, double c) {
  ShapeParams shape;
  shape.kind = ShapeKind::spheroid;
  shape.axes = {a, b, c};
  return shape;
}

TEST(SphereMesh, HasEightTimesFourToTheLevelElementsAndSixteenTimesFourToTheLevelPlusTwoNodes) {
  for (int level = 0; level <= 5; ++level) {
    const TriangleMesh mesh = unit_sphere_mesh(level);
    const int four_to_level = 1 << (2 * level);
    EXPECT_EQ(mesh.element_count(), 8 * four_to_level) << "level " << level;
    EXPECT_EQ(mesh.node_count(), 16 * four_to_level + 2) << "level " << level;
  }
  EXPECT_EQ(unit_sphere_mesh(3).element_count(), 512);  // the paper's standard grid (section 5)
  EXPECT_EQ(unit_sphere_mesh(3).node_count(), 1026);
}

TEST(SphereMesh, RejectsLevelsOutsideZeroToFive) {
  EXPECT_THROW(unit_sphere_mesh(-1), std::invalid_argument);
  EXPECT_THROW(unit_sphere_mesh(6), std::invalid_argument);
}

TEST(SphereMesh, NodesLieOnTheUnitSphere) {
  const TriangleMesh mesh = unit_sphere_mesh(3);
  for (int i = 0; i < mesh.node_count(); ++i) EXPECT_NEAR(mesh.nodes.col(i).norm(), 1.0, kRoundingTol);
}

TEST(SphereMesh, EveryNodeListsEachHoldingElementOnce) {
  const TriangleMesh mesh = unit_sphere_mesh(3);
  ASSERT_EQ(static_cast<int>(mesh.node_elements.size()), mesh.node_count());
  int entries = 0;
  for (int i = 0; i < mesh.node_count(); ++i) {
    std::set<int> elements;
    for (const auto& [e, k] : mesh.node_elements[i]) {
      EXPECT_EQ(mesh.elements[e][k], i);
      EXPECT_TRUE(elements.insert(e).second) << "node " << i << " lists element " << e << " twice";
    }
    entries += static_cast<int>(mesh.node_elements[i].size());
  }
  EXPECT_EQ(entries, 6 * mesh.element_count());  // and so every (element, local node) pair is listed
}

TEST(SphereMesh, VerticesHoldFourOrSixElementsAndMidEdgeNodesTwo) {
  const TriangleMesh mesh = unit_sphere_mesh(2);
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int k = 0; k < 6; ++k) {
      const std::size_t holders = mesh.node_elements[mesh.elements[e][k]].size();
      if (k < 3) EXPECT_TRUE(holders == 4 || holders == 6) << "vertex held by " << holders;
      else EXPECT_EQ(holders, 2u);
    }
}

TEST(SphereMesh, ElementsAreConsistentlyOrientedOutward) {
  const TriangleMesh mesh = unit_sphere_mesh(3);
  // Consistent: every directed vertex edge a -> b occurs once, and its reverse b -> a once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& element : mesh.elements)
    for (int k = 0; k < 3; ++k) ++directed[{element[k], element[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  // Outward: dx/dxi x dx/deta points away from the centre at every node of every element.
  for (int e = 0; e < mesh.element_count(); ++e)
    for (const auto& [xi, eta] : kLocalNodeCoordinates) {
      const SurfacePoint p = surface_point(element_nodes(mesh, e), xi, eta);
      EXPECT_GT(p.normal.dot(p.x), 0.9) << "element " << e;
    }
}

TEST(ShapeFunctions, AreOneAtTheirNodeZeroAtTheOthersAndSumToOne) {
  for (int j = 0; j < 6; ++j) {
    const Eigen::Matrix<double, 3, 6> N = shape_functions(kLocalNodeCoordinates[j][0], kLocalNodeCoordinates[j][1]);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(N(0, k), j == k ? 1.0 : 0.0, kRoundingTol);
  }
  const Eigen::Matrix<double, 3, 6> N = shape_functions(0.2, 0.3);
  EXPECT_NEAR(N.row(0).sum(), 1.0, kRoundingTol);
  EXPECT_NEAR(N.row(1).sum(), 0.0, kRoundingTol);
  EXPECT_NEAR(N.row(2).sum(), 0.0, kRoundingTol);
}

TEST(ShapeFunctions, DerivativesMatchCentralDifferences) {
  // Quadratic functions: central differences are exact up to rounding of size eps / step.
  constexpr double kStep = 1e-4, kDifferenceTol = 1e-10;
  const double xi = 0.23, eta = 0.41;
  const Eigen::Matrix<double, 3, 6> N = shape_functions(xi, eta);
  const Eigen::Matrix<double, 1, 6> d_xi =
      (shape_functions(xi + kStep, eta).row(0) - shape_functions(xi - kStep, eta).row(0)) / (2.0 * kStep);
  const Eigen::Matrix<double, 1, 6> d_eta =
      (shape_functions(xi, eta + kStep).row(0) - shape_functions(xi, eta - kStep).row(0)) / (2.0 * kStep);
  EXPECT_LT((N.row(1) - d_xi).cwiseAbs().maxCoeff(), kDifferenceTol);
  EXPECT_LT((N.row(2) - d_eta).cwiseAbs().maxCoeff(), kDifferenceTol);
}

TEST(SphereMesh, AreaAndVolumeConvergeAtFourthOrder) {
  // Measured (levels 1..4): area errors 1.2e-1, 8.6e-3, 5.6e-4, 3.6e-5; volume errors 6.2e-2,
  // 4.4e-3, 2.8e-4, 1.8e-5: order 3.9 for both (the quadratic interpolant is O(h^3) off the
  // sphere pointwise; the integrated error cancels one order further on this regular mesh).
  constexpr double kMinOrder = 3.6, kMaxOrder = 4.4;
  const std::vector<int> levels = {1, 2, 3, 4};
  std::vector<double> area_errors, volume_errors;
  for (int level : levels) {
    const TriangleMesh mesh = unit_sphere_mesh(level);
    area_errors.push_back(surface_area(mesh, mesh.nodes) - 4.0 * kPi);
    volume_errors.push_back(enclosed_volume(mesh, mesh.nodes) - 4.0 * kPi / 3.0);
  }
  const double area_order = observed_order(levels, area_errors);
  const double volume_order = observed_order(levels, volume_errors);
  RecordProperty("area_order", std::to_string(area_order));
  RecordProperty("volume_order", std::to_string(volume_order));
  EXPECT_GT(area_order, kMinOrder);
  EXPECT_LT(area_order, kMaxOrder);
  EXPECT_GT(volume_order, kMinOrder);
  EXPECT_LT(volume_order, kMaxOrder);
}

TEST(SurfaceGeometry, VolumeIsExactWithTheFourthDegreeRule) {
  // x . (x_xi x x_eta) is a polynomial of degree 4 on each element: rules of degree 5 and 8 agree.
  const TriangleMesh mesh = capsule_mesh(spheroid(1.0, 2.0, 3.0), 2);
  EXPECT_NEAR(enclosed_volume(mesh, mesh.nodes, 5), enclosed_volume(mesh, mesh.nodes, 8), kRoundingTol);
}

TEST(CapsuleMesh, SpheroidAndBiconcaveDiskVolumesConvergeToTheExactVolume) {
  // Both shapes are scaled to a_eq = 1, volume 4 pi / 3. Measured relative errors at levels
  // 1..4: spheroid 1:2:3: 1.5e-2, 1.0e-3, 6.7e-5, 4.2e-6; biconcave disk: 2.6e-2, 1.4e-3,
  // 8.4e-5, 5.3e-6 (order 3.9 and 4.1 from level 1; 4.0 for both between levels 3 and 4).
  constexpr double kMinOrder = 3.6;
  constexpr double kLevelFourTol = 2e-5;  // 4x the larger measured level-4 error
  ShapeParams biconcave;
  biconcave.kind = ShapeKind::biconcave;
  const std::vector<int> levels = {1, 2, 3, 4};
  for (const ShapeParams& shape : {spheroid(1.0, 2.0, 3.0), biconcave}) {
    std::vector<double> errors;
    for (int level : levels) {
      const TriangleMesh mesh = capsule_mesh(shape, level);
      errors.push_back(enclosed_volume(mesh, mesh.nodes) / (4.0 * kPi / 3.0) - 1.0);
    }
    EXPECT_GT(observed_order(levels, errors), kMinOrder);
    EXPECT_LT(std::abs(errors.back()), kLevelFourTol);
  }
}

TEST(CapsuleMesh, SpheroidNodesLieOnTheEllipsoid) {
  const ShapeParams shape = spheroid(1.0, 2.0, 3.0);
  const double scale = 1.0 / std::cbrt(6.0);  // a b c = a_eq^3
  const Eigen::Vector3d axes = scale * Eigen::Vector3d(1.0, 2.0, 3.0);
  const TriangleMesh mesh = capsule_mesh(shape, 2);
  for (int i = 0; i < mesh.node_count(); ++i)
    EXPECT_NEAR(mesh.nodes.col(i).cwiseQuotient(axes).squaredNorm(), 1.0, kRoundingTol);
}

TEST(CapsuleMesh, NinetyDegreesAboutZMapsTheXSemiAxisOntoY) {
  ShapeParams shape = spheroid(3.0, 1.0, 1.0);
  const TriangleMesh unrotated = capsule_mesh(shape, 2);
  shape.rotation = {0.0, 0.0, 90.0};
  const TriangleMesh rotated = capsule_mesh(shape, 2);
  // Node by node: (x, y, z) -> (-y, x, z).
  for (int i = 0; i < rotated.node_count(); ++i) {
    const Eigen::Vector3d p = unrotated.nodes.col(i);
    EXPECT_LT((rotated.nodes.col(i) - Eigen::Vector3d(-p(1), p(0), p(2))).norm(), kRoundingTol);
  }
  // The long semi-axis, along x before, lies along y after.
  const double long_axis = unrotated.nodes.row(0).maxCoeff();
  EXPECT_NEAR(rotated.nodes.row(1).maxCoeff(), long_axis, kRoundingTol);
  EXPECT_LT(rotated.nodes.row(0).maxCoeff(), 0.5 * long_axis);
}

}  // namespace
}  // namespace bendcap::threed
