// A 3D run continued from its checkpoint is the uninterrupted run, bit for bit: the checkpoint's
// model history holds the state the boundary-integral quadrature layout was built for
// (LayerPotentials::update keeps a layout over many evaluations), the GMRES initial guess and the
// trace points of the last row (tt_frequency_orbit).

#include <gtest/gtest.h>

#include <algorithm>

#include <sstream>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/tests/scratch_files.hpp"
#include "common/time_loop.hpp"
#include "threed/capsule_model.hpp"
#include "threed/config.hpp"
#include "threed/tests/capsule_runs.hpp"

namespace bendcap::threed {
namespace {

namespace fs = std::filesystem;

/// The figure-2 spheroid at level 2 under bending in simple shear, steps of 0.025 to step `steps`.
Params relaxation(long steps, IntegratorKind integrator) {
  Params p = test::figure2_params(2);
  p.flow.kind = FlowKind::simple_shear;  // the trace turns: tt_frequency_orbit is not 0
  p.fluid.viscosity_ratio = 3.0;  // lambda != 1: the GMRES history matters too
  p.time.integrator = integrator;
  p.time.dt = 0.025;
  p.time.t_end = 0.025 * double(steps);
  p.output.every = p.time.dt;
  p.output.snapshots = {};
  p.vtk = false;
  return p;
}

TimeLoopReport run(const CapsuleModel& model, const Params& p, const fs::path& dir,
                   const RunCheckpoint* resume = nullptr) {
  install_interrupt_handlers();
  fs::create_directories(dir);
  return run_time_loop(model, p, TimeLoopSetup{dir, true, SolverKind::threed, to_toml(p), resume});
}

// rkc carries its spectral radius and power vector in the checkpoint; ros2 carries nothing (its
// preconditioner is set up afresh at every step's state): both continue bit for bit.
TEST(ThreedRestart, TwoNStepsEqualNStepsRestartNSteps) {
  const fs::path dir = testing_support::scratch_dir("threed_restart");
  constexpr long n = 6;
  for (const IntegratorKind integrator : {IntegratorKind::rkc, IntegratorKind::ros2}) {
    const std::string name(name_of(integrator));
    SCOPED_TRACE(name);
    const CapsuleModel straight_model(relaxation(2 * n, integrator));
    const TimeLoopReport straight = run(straight_model, relaxation(2 * n, integrator), dir / name / "straight");
    ASSERT_EQ(straight.status, RunStatus::complete);

    run(CapsuleModel(relaxation(n, integrator)), relaxation(n, integrator), dir / name / "split");
    const RunCheckpoint c = read_checkpoint(dir / name / "split" / "checkpoint.bin");
    CapsuleModel resumed(relaxation(2 * n, integrator));
    resumed.restore_history(c.history);
    const TimeLoopReport split = run(resumed, relaxation(2 * n, integrator), dir / name / "split", &c);
    EXPECT_EQ(split.status, RunStatus::complete);
    EXPECT_EQ(split.final_state, straight.final_state);  // ==: bit for bit
    EXPECT_EQ(split.evaluations, straight.evaluations);
    EXPECT_EQ(testing_support::read_all(dir / name / "split" / "timeseries.csv"),
              testing_support::read_all(dir / name / "straight" / "timeseries.csv"));
    // ... including a tt_frequency_orbit that is not 0.
    const std::string series = testing_support::read_all(dir / name / "straight" / "timeseries.csv");
    const std::string last_row = series.substr(series.rfind('\n', series.size() - 2) + 1);
    std::vector<std::string> fields;
    std::stringstream in(last_row);
    for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
    const std::vector<std::string> columns = straight_model.timeseries_columns();
    ASSERT_EQ(columns.size(), fields.size());
    const auto orbit = std::find(columns.begin(), columns.end(), "tt_frequency_orbit");
    ASSERT_NE(orbit, columns.end());
    EXPECT_GT(std::stod(fields[static_cast<size_t>(orbit - columns.begin())]), 0.0);

    // Without the layout in the history (the GMRES guess kept) the continuation differs: the test can tell.
    ModelHistory without_layout = c.history;
    without_layout.erase("quadrature_layout_nodes");
    CapsuleModel forgetful(relaxation(2 * n, integrator));
    forgetful.restore_history(without_layout);
    EXPECT_NE(run(forgetful, relaxation(2 * n, integrator), dir / name / "forgetful", &c).final_state, straight.final_state);
  }
}

}  // namespace
}  // namespace bendcap::threed
