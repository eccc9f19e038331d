// The mode amplitudes of a shape.kind = "modes" capsule at t = 0 in the axisym timeseries row
// (common/shape_modes.hpp): the given amplitudes at their degrees, the others near 0.

#include <gtest/gtest.h>

#include "axisym/capsule_model.hpp"
#include "common/tests/mode_columns.hpp"

namespace bendcap {
namespace {

using test::bending_modes;
using test::initial_column;

TEST(ShapeModeColumns, AxisymFindsTheGivenAmplitudesToRounding) {
  // r = R (1 + sum eps Y) holds only the given degrees about the origin, and the centroid moves by
  // too little to add others: the spectral meridian measures the amplitudes to 4e-11 relative and
  // the other degrees at 4e-12 or below (32 elements); 1e-7 and 1e-10 leave room for rounding.
  axisym::Params p = bending_modes<axisym::Params>({{2, 0, 1e-3}, {5, 0, -2e-3}});
  p.discretization.elements = 32;
  const axisym::CapsuleModel model(p);
  EXPECT_NEAR(initial_column(model, "mode_2") / 1e-3, 1.0, 1e-7);
  EXPECT_NEAR(initial_column(model, "mode_5") / 2e-3, 1.0, 1e-7);
  for (const char* other : {"mode_3", "mode_4", "mode_6"}) EXPECT_LT(initial_column(model, other), 1e-10) << other;
}

}  // namespace
}  // namespace bendcap
