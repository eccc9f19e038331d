// Reference shapes: equal-volume scaling and the biconcave profile of eq. (5.5).

#include "common/reference_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace bendcap {
namespace {

TEST(ReferenceShapes, SpheroidHasTheVolumeOfTheEquivalentSphere) {
  ShapeParams p;
  p.kind = ShapeKind::spheroid;
  p.axes = {1.0, 2.0, 3.0};
  p.equivalent_radius = 1.5;
  const ReferenceShape shape(p);
  // Semi-axes proportional to (1, 2, 3) with a b c = a_eq^3.
  const double s = 1.5 / std::cbrt(6.0);
  EXPECT_NEAR(shape.surface(0.0, 0.0)(0), -s, 1e-14);
  EXPECT_NEAR(shape.surface(0.5 * std::numbers::pi, 0.0)(1), 2.0 * s, 1e-14);
  EXPECT_NEAR(shape.surface(0.5 * std::numbers::pi, 0.5 * std::numbers::pi)(2), 3.0 * s, 1e-14);
  EXPECT_FALSE(shape.is_axisymmetric());
}

// Eq. (5.5): V = 1.574 R0^3 is the paper's rounded red-cell figure for this profile.
TEST(ReferenceShapes, BiconcaveVolumeAndScaling) {
  EXPECT_NEAR(unit_biconcave_volume(), 1.574, 0.01);
  ShapeParams p;
  p.kind = ShapeKind::biconcave;
  const ReferenceShape shape(p);
  const double R0 = shape.meridian(0.5 * std::numbers::pi)(1);
  EXPECT_NEAR(unit_biconcave_volume() * R0 * R0 * R0, 4.0 * std::numbers::pi / 3.0, 1e-12);
  // Dimple: the thickness at the centre (0.207 R0) is less than at sigma = 0.7 R0.
  const double centre = 2.0 * std::abs(shape.meridian(0.0)(0));
  const double theta = std::asin(0.7);
  EXPECT_NEAR(centre, 0.207 * R0, 1e-12);
  EXPECT_GT(2.0 * std::abs(shape.meridian(theta)(0)), 2.0 * centre);
  EXPECT_TRUE(shape.is_axisymmetric());
}

}  // namespace
}  // namespace bendcap
