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
  // r = R (1 + sum eps Y) holds only the given degrees about the origin, and the centroid moves by
  // too little to add others: the spectral meridian measures the amplitudes to 4e-11 relative and
  // the other degrees at 4e-12 or below (32 elements); 1e-7 and 1e-10 leave room for rounding.
  RunParams p = bending_modes({{2, 0, 1e-3}, {5, 0, -2e-3}});
  p.discretization.elements = 32;
  const axisym::CapsuleModel model(p);
  EXPECT_NEAR(initial_column(model, "mode_2") / 1e-3, 1.0, 1e-7);
  EXPECT_NEAR(initial_column(model, "mode_5") / 2e-3, 1.0, 1e-7);
  for (const char* other : {"mode_3", "mode_4", "mode_6"}) EXPECT_LT(initial_column(model, other), 1e-10) << other;
}

TEST(ShapeModeColumns, ThreedFindsTheGivenAmplitudeAboveTheContentOfItsMesh) {
  // Level 3: the octahedral mesh of a sphere has degree-4 and 6 content of 2.5e-5 and 1.8e-5
  // (cubic symmetry) and none of degree 2, 3 or 5 (1e-15).
  RunParams sphere;
  sphere.shape.kind = ShapeKind::sphere;
  sphere.shape.axes = ShapeParams{}.axes;
  sphere.bending.modulus = 1.0;
  sphere.discretization.level = 3;
  const threed::CapsuleModel round(sphere);
  for (const char* none : {"mode_2", "mode_3", "mode_5"}) EXPECT_LT(initial_column(round, none), 1e-12) << none;
  EXPECT_NEAR(initial_column(round, "mode_4"), 2.5e-5, 0.5e-5);
  // One mode of 5e-3: found within 2.4e-4, 7.3e-4 and 1.6e-3 relative for l = 2, 3, 4 (l = 4 on
  // top of the mesh's own degree-4 content, 0.5 % of 5e-3); 5e-3 is what the mesh content allows.
  for (const ShapeMode& mode : {ShapeMode{2, 0, 5e-3}, ShapeMode{3, 2, 5e-3}, ShapeMode{4, -1, 5e-3}}) {
    RunParams p = bending_modes({mode});
    p.discretization.level = 3;
    const threed::CapsuleModel model(p);
    EXPECT_NEAR(initial_column(model, "mode_" + std::to_string(mode.degree)) / mode.amplitude, 1.0, 5e-3)
        << "l = " << mode.degree << ", m = " << mode.order;
  }
}

}  // namespace
}  // namespace bendcap
