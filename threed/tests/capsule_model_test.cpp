// The 3D capsule model against identities, linear theory and published curves (validation
// ladder, rungs 1-4; rung 5, against the axisymmetric solver, is in validation/tests). Runs at
// level 3 are labelled slow.

#include "threed/capsule_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "common/time_integrators.hpp"
#include "threed/load_smoothing.hpp"
#include "threed/net_load.hpp"
#include "threed/plane_trace.hpp"
#include "threed/tests/capsule_runs.hpp"

namespace bendcap::threed {
namespace {

using test::decay_rate;
using test::drop_params;
using test::shear_history;

// node_motion = normal: each node moves with (n . u) n of the fluid velocity u of evaluate().
TEST(ThreedNodeMotion, NormalMotionKeepsTheNormalPartOfTheFluidVelocity) {
  Params p = drop_params(1.0, 2);
  p.shape.axes = {1.0, 2.0, 2.0};
  p.discretization.node_motion = NodeMotion::normal;
  const CapsuleModel model(p);
  const CapsuleEvaluation ev = model.evaluate(model.initial_state());
  const Eigen::VectorXd v = model.velocity(model.initial_state());
  double tangential = 0.0, normal_gap = 0.0, scale = ev.velocity.colwise().norm().maxCoeff();
  for (int i = 0; i < model.mesh().node_count(); ++i) {
    const Eigen::Vector3d n = ev.loads.normals.col(i), vi = v.segment<3>(3 * i);
    tangential = std::max(tangential, (vi - n.dot(vi) * n).norm());
    normal_gap = std::max(normal_gap, std::abs(n.dot(vi) - n.dot(ev.velocity.col(i))));
  }
  EXPECT_GT(scale, 0.1);  // the oblate drop does move
  EXPECT_LT(tangential, 1e-12 * scale);
  EXPECT_LT(normal_gap, 1e-12 * scale);
}

// tt_frequency of a capsule turned rigidly about z at angular velocity omega: its tracked point
// makes a half revolution in pi / omega, so 4 pi / (k T) = 2 omega / k from then on, 0 before;
// tt_frequency_orbit, from the turn of all trace points between rows, is the same from the second row.
TEST(ThreedTankTreading, FrequencyOfARigidRotationIsTwiceItsAngularVelocityOverTheShearRate) {
  Params p = drop_params(1.0, 1);
  p.shape.axes = {1.0, 2.0, 2.0};
  p.flow.kind = FlowKind::simple_shear;
  p.flow.rate = 0.5;
  const CapsuleModel model(p);
  const Eigen::Matrix3Xd nodes = Eigen::Map<const Eigen::Matrix3Xd>(model.initial_state().data(), 3, model.mesh().node_count());
  const double omega = 0.8;
  const std::vector<std::string> columns = model.timeseries_columns();
  const auto f_column = std::find(columns.begin(), columns.end(), "tt_frequency") - columns.begin();
  const auto orbit_column = std::find(columns.begin(), columns.end(), "tt_frequency_orbit") - columns.begin();
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.1 * i;
    const Eigen::Matrix3Xd turned = Eigen::AngleAxisd(-omega * t, Eigen::Vector3d::UnitZ()).toRotationMatrix() * nodes;
    const std::vector<double> row = model.timeseries_row(t, Eigen::Map<const Eigen::VectorXd>(turned.data(), turned.size()));
    if (omega * t < std::numbers::pi - 1e-9) EXPECT_EQ(row[f_column], 0.0) << "t = " << t;
    else EXPECT_NEAR(row[f_column], 2.0 * omega / p.flow.rate, 1e-9) << "t = " << t;  // angles linear in t: interpolation exact
    if (i == 0) EXPECT_EQ(row[orbit_column], 0.0);
    else EXPECT_NEAR(row[orbit_column], 2.0 * omega / p.flow.rate, 1e-9) << "t = " << t;  // a uniform turn: exact
  }
}

// Uniform tension on a sphere: the single layer of n vanishes, so the capsule stays still up to
// discretisation error, which falls with level (measured max |u|: 9.5e-3, 1.6e-3, 2.7e-4 at
// levels 1-3, order ~2.6).
TEST(ThreedIdentities, SphereUnderUniformTensionStaysStillToDiscretisationAccuracy) {
  double previous = 0.0;
  for (int level = 1; level <= 3; ++level) {
    Params p;
    p.shape.kind = ShapeKind::sphere;
    p.membrane.law = MembraneLawKind::none;
    p.membrane.surface_tension = 1.0;
    p.discretization.level = level;
    const CapsuleModel model(p);
    const double u = model.evaluate(model.initial_state()).velocity.colwise().norm().maxCoeff();
    std::printf("    level %d: max |u| = %.3e\n", level, u);
    if (level > 1) {
      EXPECT_GT(std::log2(previous / u), 2.0) << "level " << level;
    }
    previous = u;
  }
  EXPECT_LT(previous, 5e-4);
}

// discretization.quadrature_points sets the Gauss points of the singular elements' polar rules:
// the velocity of a tense 1:2:3 ellipsoid (level 2) converges as they rise, against 8 points
// (measured gaps, relative to the largest velocity: 1.3e-2, 3.8e-4, 1.1e-5 at 2, 4, 6 points).
TEST(ThreedQuadrature, SingularGaussPointsOfTheConfigurationConverge) {
  Params p;
  p.shape.kind = ShapeKind::spheroid;
  p.shape.axes = {1.0, 2.0, 3.0};
  p.membrane.law = MembraneLawKind::none;
  p.membrane.surface_tension = 1.0;
  p.discretization.level = 2;
  const auto velocity = [&p](int points) {
    p.discretization.quadrature_points = points;
    const CapsuleModel model(p);
    return Eigen::Matrix3Xd(model.evaluate(model.initial_state()).velocity);
  };
  const Eigen::Matrix3Xd reference = velocity(8);
  double previous = 0.0;
  for (int points : {2, 4, 6}) {
    const double gap = (velocity(points) - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
    std::printf("    %d points: max gap to 8 points %.2e\n", points, gap);
    if (points > 2) {
      EXPECT_LT(gap, 0.3 * previous) << points << " points";
    }
    previous = gap;
  }
  EXPECT_LT(previous, 3e-5);  // 6 points, the default: far below the level-2 discretization error
}

// Reflection symmetry about z = 0 (the paper's option): the same motion as the full computation,
// at half the targets; the state stays an exact mirror image. On a symmetric state the full
// computation is symmetric to rounding (measured gap 8e-16 at lambda = 1) and to the GMRES
// tolerance 1e-10 at lambda != 1 (measured 5e-12).
TEST(ThreedSymmetry, MirroredHalfComputationMatchesTheFullOne) {
  for (double lambda : {1.0, 3.0}) {
    Params p;
    p.shape.kind = ShapeKind::spheroid;
    p.shape.axes = {1.3, 1.0, 0.9};
    p.shape.rotation = {0.0, 0.0, 30.0};
    p.membrane.law = MembraneLawKind::pozrikidis2001;
    p.membrane.elastic_modulus = 10.0;
    p.flow.kind = FlowKind::simple_shear;
    p.fluid.viscosity_ratio = lambda;
    p.discretization.level = 2;
    const CapsuleModel full(p);
    p.discretization.symmetry = SymmetryKind::z0;
    const CapsuleModel half(p);
    const Eigen::Matrix3Xd u_full = full.evaluate(full.initial_state()).velocity;
    const Eigen::Matrix3Xd u_half = half.evaluate(half.initial_state()).velocity;
    const double gap = (u_full - u_half).cwiseAbs().maxCoeff() / u_full.cwiseAbs().maxCoeff();
    std::printf("    lambda = %g: max velocity gap full vs z0 symmetry %.2e (relative)\n", lambda, gap);
    EXPECT_LT(gap, 1e-9);
    // The symmetric velocity is an exact mirror image.
    const std::vector<int> mirror = z_mirror_nodes(half.mesh());
    for (int i = 0; i < half.mesh().node_count(); ++i) {
      EXPECT_EQ(u_half(0, i), u_half(0, mirror[i]));
      EXPECT_EQ(u_half(2, i), -u_half(2, mirror[i]));
    }
  }
}

// discretization.load_smoothing moves the traction jump between nodes but keeps its net force and
// torque (threed/net_load.hpp). A biconcave disk with a flat bending reference has large bending
// loads at rest; a smooth shear of its nodes breaks the symmetries that would zero the net load
// by themselves. Measured, in units of the largest load: two sweeps change the load by 0.70 and
// alone raise its torque from 3.1e-3 to 4.4e-2; with the restoration it stays at 3.1e-3 to rounding.
TEST(ThreedLoadSmoothing, KeepsTheNetForceAndTorqueOfTheLoad) {
  Params p;
  p.shape.kind = ShapeKind::biconcave;
  p.shape.rotation = {10.0, 0.0, -45.0};
  p.membrane.law = MembraneLawKind::pozrikidis2001;
  p.membrane.elastic_modulus = 5.0;
  p.bending.modulus = 0.2;
  p.discretization.level = 2;
  const CapsuleModel paper_scheme(p);
  p.discretization.load_smoothing = 2;
  const CapsuleModel smoothed(p);
  Eigen::VectorXd state = paper_scheme.initial_state();
  for (Eigen::Index i = 0; i < state.size(); i += 3) {
    const double x = state(i), y = state(i + 1), z = state(i + 2);
    state.segment<3>(i) += 0.05 * Eigen::Vector3d(std::sin(2.0 * y) + z * z, x * std::cos(3.0 * z), x * y);
  }
  const Eigen::Matrix3Xd df = paper_scheme.evaluate(state).loads.df;
  const Eigen::Matrix3Xd df_smoothed = smoothed.evaluate(state).loads.df;
  const LoadMoments moments = load_moments(paper_scheme.mesh(), CapsuleModel::as_nodes(state));
  const std::vector<std::vector<int>> neighbours = element_neighbours(paper_scheme.mesh());
  const Eigen::Matrix3Xd df_swept = smooth_over_neighbours(
      neighbours, kLoadSmoothingWeight, smooth_over_neighbours(neighbours, kLoadSmoothingWeight, df));
  const NetLoad net = net_load(moments, df), net_smoothed = net_load(moments, df_smoothed),
                net_swept = net_load(moments, df_swept);
  const double scale = df.cwiseAbs().maxCoeff();
  std::printf("    change %.2f of the largest load; torque %.2e, swept %.2e, restored %.2e (of it)\n",
              (df_smoothed - df).cwiseAbs().maxCoeff() / scale, net.torque.norm() / scale,
              net_swept.torque.norm() / scale, net_smoothed.torque.norm() / scale);
  EXPECT_GT((df_smoothed - df).cwiseAbs().maxCoeff(), 0.1 * scale);
  EXPECT_GT((net_swept.torque - net.torque).norm(), 1e-4 * scale);  // what the restoration undoes
  EXPECT_LT((net_smoothed.force - net.force).norm(), 1e-12 * scale);
  EXPECT_LT((net_smoothed.torque - net.torque).norm(), 1e-12 * scale);
}

// Drop l = 2 rate at level 3 within 2 % of 40 (lambda + 1) / ((2 lambda + 3)(19 lambda + 16))
// (issue acceptance; measured -0.83 % at lambda = 1, -0.78 % at lambda = 5 with eps = 0.02, whose
// own nonlinear shift is -0.8 %, measured with the axisymmetric solver; the paper's node-wise
// scheme: +1.1 %, +0.5 %).
TEST(ThreedRelaxationSlow, DropL2RateWithinTwoPercentAtLevel3) {
  for (double lambda : {1.0, 5.0}) {
    const double theory = 40.0 * (lambda + 1.0) / ((2.0 * lambda + 3.0) * (19.0 * lambda + 16.0));
    const double rate = decay_rate(CapsuleModel(drop_params(lambda, 3)), IntegratorKind::rk4, 1.0, 10);
    std::printf("    drop lambda = %g: rate %.6f, theory %.6f (%+.2f %%)\n", lambda, rate, theory, 100 * (rate / theory - 1));
    EXPECT_NEAR(rate / theory, 1.0, 0.02);
  }
}

// Bending alone, flat reference: the l = 2 rate 72/35 kappa_B / (mu a^3) of
// docs/bending_mode_theory.md within 2 % (measured -1.27 %, the node-wise scheme -0.8 %; the
// nonlinear shift at eps = 0.02 is about -0.8 %).
TEST(ThreedRelaxationSlow, BendingL2RateWithinTwoPercentAtLevel3) {
  Params p = drop_params(1.0, 3);
  p.membrane.surface_tension = 0.0;
  p.bending.modulus = 1.0;
  const double rate = decay_rate(CapsuleModel(p), IntegratorKind::rkc, 0.1, 25);
  std::printf("    bending: rate %.6f, theory %.6f (%+.2f %%)\n", rate, 72.0 / 35.0, 100 * (rate / (72.0 / 35.0) - 1));
  EXPECT_NEAR(rate / (72.0 / 35.0), 1.0, 0.02);
}

double interpolate(const std::vector<std::pair<double, double>>& h, double t) {
  auto it = std::lower_bound(h.begin(), h.end(), std::make_pair(t, -1e300));
  if (it == h.begin()) return it->second;
  if (it == h.end()) return h.back().second;
  const auto& [t1, d1] = *it;
  const auto& [t0, d0] = *(it - 1);
  return d0 + (d1 - d0) * (t - t0) / (t1 - t0);
}

std::vector<std::pair<double, double>> read_reference(const std::string& name) {
  std::ifstream in(std::string(BENDCAP_SOURCE_DIR) + "/data/reference/" + name);
  std::vector<std::pair<double, double>> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream row(line);
    double kt, D;
    if (row >> kt >> D) points.emplace_back(kt, D);
  }
  std::sort(points.begin(), points.end());
  return points;
}

// Published curves: D_xy(kt) within 0.015 of Ramanujan & Pozrikidis (1998) at G = 0.05 and 0.1
// (digitisation accuracy about 0.005), at every digitised point up to kt = 3.
TEST(ThreedShearSlow, DeformationFollowsRamanujanPozrikidis1998) {
  for (auto [G, file] : {std::pair{0.05, "rp1998_sphere_G0.05.csv"}, std::pair{0.1, "rp1998_sphere_G0.1.csv"}}) {
    const auto history = shear_history(G, 3, 3.0, 0.01);
    const auto reference = read_reference(file);
    ASSERT_GT(reference.size(), 10u);
    double worst = 0.0;
    for (const auto& [kt, D] : reference)
      if (kt <= 3.0) worst = std::max(worst, std::abs(interpolate(history, kt) - D));
    std::printf("    G = %g: max |D_xy - RP1998| = %.4f over kt <= 3\n", G, worst);
    EXPECT_LT(worst, 0.015);
  }
}

// Small deformation: D = (25/4) G for law (4.5) (Barthes-Biesel & Rallison 1981) within 3 %.
// At G = 0.005 the capsule is steady from kt ~ 0.4 (elastic relaxation is fast); D_xy is the mean
// over kt in [0.5, 1] (measured 0.03126, +0.02 %; the node-wise scheme: 0.03115, and its D_xy
// drifts upward after kt ~ 1, where the spectral one stays steady to kt = 10).
TEST(ThreedShearSlow, SmallDeformationMatchesBarthesBiesel) {
  const double G = 0.005;
  const auto history = shear_history(G, 3, 1.0, 0.005);
  double D = 0.0;
  int count = 0;
  for (const auto& [kt, d] : history)
    if (kt >= 0.5) D += d, ++count;
  D /= count;
  std::printf("    G = %g: steady D_xy = %.5f, theory %.5f (%+.2f %%)\n", G, D, 6.25 * G, 100 * (D / (6.25 * G) - 1));
  EXPECT_NEAR(D / (6.25 * G), 1.0, 0.03);
}

}  // namespace
}  // namespace bendcap::threed
