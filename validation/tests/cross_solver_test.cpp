// The two solvers in one process: the 3D solver's convergence against the axisymmetric one (rung
// 5 of the validation ladder). The harness compares them run against run (bendcap-validate); these
// tests need both libraries, and validation/ is where the code that needs both lives.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "axisym/capsule_model.hpp"
#include "threed/capsule_model.hpp"
#include "threed/tests/capsule_runs.hpp"

namespace bendcap {
namespace {

using threed::test::decay_rate;
using threed::test::drop_params;
using threed::test::shear_history;

// Mesh convergence from level 2 to 4 (issue acceptance), for one relaxation and one shear case:
// the drop rate against the axisymmetric solver at the same eps = 0.02 (the nonlinear reference,
// spectrally accurate), and D_xy(kt = 0.5) at G = 0.1 against the level-4 value. Measured: rate
// errors 2.2e-3, 8.0e-5, 1.4e-5 at levels 2, 3, 4 (the node-wise scheme: 0.15, 1.9e-2, 2.7e-3);
// D_xy 0.20233, 0.20262, 0.20264.
TEST(CrossSolverSlow, ThreedRelaxationAndShearConvergeFromLevel2To4) {
  axisym::Params axi;
  static_cast<RunParams&>(axi) = drop_params(1.0, 0);  // the same physics
  axi.discretization.elements = 32;
  const double reference = decay_rate(axisym::CapsuleModel(axi), IntegratorKind::rk4, 1.0, 10);
  std::vector<double> rate_error, shear;
  for (int level = 2; level <= 4; ++level) {
    rate_error.push_back(std::abs(decay_rate(threed::CapsuleModel(drop_params(1.0, level)), IntegratorKind::rk4, 1.0, 10) / reference - 1.0));
    shear.push_back(shear_history(0.1, level, 0.5, 0.01).back().second);
    std::printf("    level %d: drop-rate error vs axisym %.3e, D_xy(kt = 0.5, G = 0.1) = %.5f\n", level, rate_error.back(),
                shear.back());
  }
  EXPECT_LT(rate_error[2], rate_error[1]);
  EXPECT_LT(rate_error[1], rate_error[0]);
  EXPECT_LT(std::abs(shear[1] - shear[2]), std::abs(shear[0] - shear[2]));
}

}  // namespace
}  // namespace bendcap
