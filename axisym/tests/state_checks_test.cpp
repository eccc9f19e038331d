// The axisymmetric model's checks for the time loop: degenerate meridians are diagnosed, the
// initial one passes; the model keeps no history.

#include <gtest/gtest.h>

#include "axisym/capsule_model.hpp"

namespace bendcap::axisym {
namespace {

CapsuleModel spheroid_model() {
  Params p;
  p.bending.modulus = 1.0;
  p.discretization.elements = 16;
  return CapsuleModel(p);
}

TEST(AxisymStateChecks, TheInitialMeridianPasses) {
  const CapsuleModel model = spheroid_model();
  EXPECT_EQ(model.state_trouble(model.initial_state()), "");
  EXPECT_EQ(model.evaluation_trouble(), "");
}

TEST(AxisymStateChecks, AMarkerAcrossTheAxisIsDiagnosed) {
  const CapsuleModel model = spheroid_model();
  const int n = model.markers();
  Eigen::VectorXd y = model.initial_state();
  y(n + 5) = -0.01;  // sigma of marker 5
  EXPECT_NE(model.state_trouble(y).find("marker crossed the axis: marker 5"), std::string::npos)
      << model.state_trouble(y);
}

TEST(AxisymStateChecks, CollapsedOrCrossingMarkersAreDiagnosed) {
  const CapsuleModel model = spheroid_model();
  const int n = model.markers();
  Eigen::VectorXd collapsed = model.initial_state();
  collapsed(7) = collapsed(8), collapsed(n + 7) = collapsed(n + 8);  // markers 7 and 8 coincide
  EXPECT_NE(model.state_trouble(collapsed).find("markers collapsed: markers 7 and 8"), std::string::npos)
      << model.state_trouble(collapsed);
  Eigen::VectorXd swapped = model.initial_state();
  std::swap(swapped(6), swapped(9));  // markers 6 and 9 change places: the meridian crosses itself
  std::swap(swapped(n + 6), swapped(n + 9));
  EXPECT_NE(model.state_trouble(swapped).find("markers crossed"), std::string::npos) << model.state_trouble(swapped);
}

TEST(AxisymStateChecks, TheHistoryIsEmptyAndOnlyTheEmptyOneIsAccepted) {
  CapsuleModel model = spheroid_model();
  EXPECT_TRUE(model.save_history().empty());
  EXPECT_NO_THROW(model.restore_history({}));
  EXPECT_THROW(model.restore_history({{"last_velocity", {1.0}}}), CheckpointError);
}

}  // namespace
}  // namespace bendcap::axisym
