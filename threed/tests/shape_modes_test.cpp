// The mode amplitudes of a shape.kind = "modes" capsule at t = 0 in the 3D timeseries row
// (common/shape_modes.hpp): the given amplitude at its degree, the others near 0.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "common/tests/mode_columns.hpp"
#include "threed/capsule_model.hpp"

namespace bendcap {
namespace {

using test::bending_modes;
using test::initial_column;

TEST(ShapeModeColumns, ThreedFindsTheGivenAmplitudeAboveTheContentOfItsMesh) {
  // Level 3: the octahedral mesh of a sphere has degree-4 and 6 content of 2.5e-5 and 1.8e-5
  // (cubic symmetry) and none of degree 2, 3 or 5 (1e-15).
  threed::Params sphere;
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
    threed::Params p = bending_modes<threed::Params>({mode});
    p.discretization.level = 3;
    const threed::CapsuleModel model(p);
    EXPECT_NEAR(initial_column(model, "mode_" + std::to_string(mode.degree)) / mode.amplitude, 1.0, 5e-3)
        << "l = " << mode.degree << ", m = " << mode.order;
  }
}

}  // namespace
}  // namespace bendcap
