// The mode amplitudes of a shape.kind = "modes" capsule at t = 0 in both solvers' timeseries rows
// (common/shape_modes.hpp): the given amplitude at its degree, the others near 0.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "axisym/capsule_model.hpp"
#include "threed/capsule_model.hpp"

namespace bendcap {
namespace {

RunParams bending_modes(std::vector<ShapeMode> modes) {
  RunParams p;
  p.membrane.law = MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.shape.kind = ShapeKind::modes;
  p.shape.modes = std::move(modes);
  return p;
}

/// The value of column `name` in a model's row at t = 0.
template <class Model>
double initial_column(const Model& model, const std::string& name) {
  const std::vector<std::string> columns = model.timeseries_columns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::runtime_error("no column " + name);
  return model.timeseries_row(0.0, model.initial_state())[static_cast<size_t>(it - columns.begin())];
}

TEST(ShapeModeColumns, AxisymFindsTheGivenAmplitudesToRounding) {
  RunParams p = bending_modes({{2, 0, 1e-3}, {5, 0, -2e-3}});
  p.discretization.elements = 32;
  const axisym::CapsuleModel model(p);
  // Two modes of 1e-3: their product puts O(1e-6) into the other degrees and the amplitudes.
  EXPECT_NEAR(initial_column(model, "mode_2"), 1e-3, 1e-5);
  EXPECT_NEAR(initial_column(model, "mode_5"), 2e-3, 1e-5);
  for (const char* other : {"mode_3", "mode_4", "mode_6"}) EXPECT_LT(initial_column(model, other), 1e-5) << other;
  // One mode alone: exact to the quadrature.
  const axisym::CapsuleModel single(bending_modes({{3, 0, 1e-3}}));
  EXPECT_NEAR(initial_column(single, "mode_3") / 1e-3, 1.0, 1e-3);
}

TEST(ShapeModeColumns, ThreedFindsTheGivenAmplitudeAboveTheContentOfItsMesh) {
  // Level 3: the octahedral mesh of a sphere has degree-4 and 6 content of about 2e-5 (cubic
  // symmetry) and none of degree 2, 3 or 5.
  RunParams sphere = bending_modes({{2, 0, 1e-9}});
  sphere.discretization.level = 3;
  const threed::CapsuleModel round(sphere);
  EXPECT_LT(initial_column(round, "mode_2"), 1e-6);
  EXPECT_LT(initial_column(round, "mode_3"), 1e-6);
  EXPECT_LT(initial_column(round, "mode_4"), 1e-4);
  for (const ShapeMode& mode : {ShapeMode{2, 0, 5e-3}, ShapeMode{3, 2, 5e-3}, ShapeMode{4, -1, 5e-3}}) {
    RunParams p = bending_modes({mode});
    p.discretization.level = 3;
    const threed::CapsuleModel model(p);
    EXPECT_NEAR(initial_column(model, "mode_" + std::to_string(mode.degree)) / mode.amplitude, 1.0, 0.02)
        << "l = " << mode.degree << ", m = " << mode.order;
  }
}

}  // namespace
}  // namespace bendcap
