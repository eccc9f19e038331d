// The 3D model's checks and history for the time loop: a folded element is diagnosed, the
// initial mesh passes, folded or non-finite stage states are refused; the history (GMRES warm start, last solve, tracked angles) round-trips.

#include <gtest/gtest.h>

#include <limits>

#include "threed/capsule_model.hpp"

namespace bendcap::threed {
namespace {

Params spheroid_params(double lambda) {
  Params p;
  p.bending.modulus = 1.0;
  p.fluid.viscosity_ratio = lambda;
  p.discretization.level = 1;
  return p;
}

TEST(ThreedStateChecks, TheInitialMeshPasses) {
  const CapsuleModel model(spheroid_params(1.0));
  EXPECT_EQ(model.state_trouble(model.initial_state()), "");
  EXPECT_EQ(model.evaluation_trouble(), "");
}

TEST(ThreedStateChecks, ANodePushedThroughTheSurfaceIsADegenerateElement) {
  const CapsuleModel model(spheroid_params(1.0));
  Eigen::VectorXd y = model.initial_state();
  const int node = 0;  // a vertex of the octahedron: pushed to the far side of the capsule
  y.segment<3>(3 * node) *= -0.5;
  const std::string trouble = model.state_trouble(y);
  EXPECT_NE(trouble.find("degenerate element: element "), std::string::npos) << trouble;
  EXPECT_NE(trouble.find("times its initial value"), std::string::npos) << trouble;
}

TEST(ThreedStateChecks, AShrunkenElementIsDegenerateAndAUniformScalingIsNot) {
  const CapsuleModel model(spheroid_params(1.0));
  EXPECT_EQ(model.state_trouble(0.5 * model.initial_state()), "") << "a quarter of the area everywhere is fine";
  Eigen::VectorXd y = model.initial_state();
  const std::array<int, 6> e = model.mesh().elements[0];
  const Eigen::Vector3d centre = y.segment<3>(3 * e[0]);
  for (int k : e) y.segment<3>(3 * k) = centre + 1e-3 * (y.segment<3>(3 * k) - centre);  // area ~ 1e-6
  EXPECT_NE(model.state_trouble(y).find("degenerate element"), std::string::npos);
}

// A stage of an unstable step may hand the model a folded or non-finite state: the evaluation is
// refused (NaN velocities, the reason in evaluation_trouble) instead of integrating over it (whose
// polar rules need a non-degenerate metric); the next good state clears it.
TEST(ThreedStateChecks, FoldedOrNonFiniteStageStatesAreRefused) {
  const CapsuleModel model(spheroid_params(1.0));
  Eigen::VectorXd folded = model.initial_state();
  folded.segment<3>(0) *= -0.5;
  EXPECT_FALSE(model.velocity(folded).allFinite());
  EXPECT_NE(model.evaluation_trouble().find("refused at a stage state: degenerate element"), std::string::npos)
      << model.evaluation_trouble();
  Eigen::VectorXd not_finite = model.initial_state();
  not_finite(4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(model.velocity(not_finite).allFinite());
  EXPECT_NE(model.evaluation_trouble().find("not finite"), std::string::npos) << model.evaluation_trouble();
  EXPECT_TRUE(model.velocity(model.initial_state()).allFinite());
  EXPECT_EQ(model.evaluation_trouble(), "");
}

TEST(ThreedStateChecks, TheHistoryRoundTripsAndTheRowsDependOnIt) {
  CapsuleModel a(spheroid_params(5.0));
  const Eigen::VectorXd y = a.initial_state();
  a.velocity(y);  // a GMRES solve: sets the warm start and the last solve
  a.timeseries_row(0.0, y);
  const ModelHistory h = a.save_history();
  EXPECT_EQ(h.at("guess_corrections").size(), y.size());  // one past solve
  EXPECT_EQ(h.at("last_solve").size(), 3u);
  EXPECT_EQ(h.at("tracked_angles").size(), 2u);
  CapsuleModel b(spheroid_params(5.0));
  b.restore_history(h);
  EXPECT_EQ(b.save_history(), h);
  EXPECT_EQ(b.timeseries_row(0.01, y), a.timeseries_row(0.01, y));
  EXPECT_EQ(b.velocity(y), a.velocity(y));  // the same warm start: the same iterations, bit for bit
  ModelHistory wrong = h;
  wrong["guess_corrections"].push_back(0.0);
  EXPECT_THROW(b.restore_history(wrong), CheckpointError);
}

}  // namespace
}  // namespace bendcap::threed
