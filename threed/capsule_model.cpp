#include "threed/capsule_model.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "common/output.hpp"
#include "common/timeseries_columns.hpp"
#include "threed/plane_loads.hpp"
#include "threed/plane_trace.hpp"
#include "threed/surface_geometry.hpp"
#include "threed/vtk_output.hpp"

namespace bendcap::threed {

namespace {

// The area element at local node k of an element with node positions X [3 x 6], signed by the
// side of the element's flat triangle it faces: a curved element folding over itself turns it
// negative at some node before it can vanish.
double signed_area_element(const Eigen::Matrix<double, 3, 6>& X, int k) {
  const auto [xi, eta] = kLocalNodeCoordinates[k];
  const SurfacePoint p = surface_point(X, xi, eta);
  const Eigen::Vector3d flat = (X.col(1) - X.col(0)).cross(X.col(2) - X.col(0)).normalized();
  return p.x_xi.cross(p.x_eta).dot(flat);
}

}  // namespace

CapsuleModel::CapsuleModel(const Params& params)
    : params_(params),
      mesh_(capsule_mesh(params.shape, params.discretization.level)),
      mechanics_(mesh_, params),
      symmetry_(mesh_, params.discretization.symmetry == SymmetryKind::z0),
      trace_nodes_(nodes_on_plane_z0(mesh_)),
      tank_treading_(mesh_, trace_nodes_, params.flow.rate, params.flow.kind == FlowKind::simple_shear),
      solver_(mesh_, params),
      multigrid_(params.time.integrator != IntegratorKind::ros2
                     ? std::nullopt
                     : mechanics_.stiffness_multigrid(2.0 / ((1.0 + params.fluid.viscosity_ratio) *
                                                             params.fluid.viscosity * params.shape.equivalent_radius))) {
  initial_area_elements_.resize(mesh_.element_count());
  for (int e = 0; e < mesh_.element_count(); ++e)
    for (int k = 0; k < 6; ++k) initial_area_elements_[e][k] = signed_area_element(element_nodes(mesh_, e), k);
}

Eigen::VectorXd CapsuleModel::initial_state() const {
  return Eigen::Map<const Eigen::VectorXd>(mesh_.nodes.data(), mesh_.nodes.size());
}

CapsuleEvaluation CapsuleModel::refused(std::string why) const {
  refusal_ = std::move(why);
  CapsuleEvaluation out;
  out.velocity = Eigen::Matrix3Xd::Constant(3, mesh_.node_count(), std::numeric_limits<double>::quiet_NaN());
  return out;
}

CapsuleEvaluation CapsuleModel::evaluate(const Eigen::VectorXd& state) const {
  const Eigen::Matrix3Xd nodes = as_nodes(state);
  CapsuleEvaluation out;
  // A stage of an unstable step can hand over a non-finite or folded state: refuse it rather than
  // integrate over it (the time loop reports why, with the last good state).
  refusal_.clear();
  if (!state.allFinite()) return refused("velocity evaluation refused: a stage state is not finite");
  if (const std::string folded = state_trouble(state); !folded.empty())
    return refused("velocity evaluation refused at a stage state: " + folded);
  const auto start = std::chrono::steady_clock::now();
  out.loads = mechanics_.traction_jump(mesh_, nodes);
  out.timings.loads = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  VelocitySolver::Outcome solved = solver_.solve(nodes, out.loads.df, symmetry_);
  static_cast<SolveTimings&>(out.timings) = solved.timings;
  if (!solved.refusal.empty()) return refused(std::move(solved.refusal));
  out.solve = solved.solve;
  out.velocity = symmetry_.node_velocities(solved.at_targets);
  return out;
}

LinearOperator CapsuleModel::stage_preconditioner(const Eigen::VectorXd& state, double gamma_dt) const {
  if (!multigrid_) return {};
  multigrid_->prepare(as_nodes(state), gamma_dt);
  return [this](const Eigen::VectorXd& r) -> Eigen::VectorXd { return multigrid_->apply(r); };
}

Eigen::VectorXd CapsuleModel::velocity(const Eigen::VectorXd& state) const {
  const CapsuleEvaluation ev = evaluate(state);
  Eigen::Matrix3Xd u = ev.velocity;
  // A refused evaluation has NaN velocities and no loads: it passes through.
  if (params_.discretization.node_motion == NodeMotion::normal && ev.loads.normals.cols() == u.cols()) {
    // Each node moves with the normal part of the fluid velocity, (n . u) n, n the node normal.
    for (Eigen::Index i = 0; i < u.cols(); ++i) u.col(i) = ev.loads.normals.col(i).dot(u.col(i)) * ev.loads.normals.col(i);
  }
  return Eigen::Map<const Eigen::VectorXd>(u.data(), u.size());
}

ShapeDiagnostics CapsuleModel::diagnostics(const Eigen::VectorXd& state) const {
  const Eigen::Matrix3Xd nodes = as_nodes(state);
  return diagnostics_of(nodes, sample_surface(mesh_, nodes, triangle_rule(kDiagnosticsOrder)));
}

ShapeDiagnostics CapsuleModel::diagnostics_of(const Eigen::Matrix3Xd& nodes, const SurfaceSamples& samples) {
  ShapeDiagnostics d;
  d.volume = enclosed_volume(samples);
  d.area = surface_area(samples);
  d.a = 0.5 * (nodes.row(0).maxCoeff() - nodes.row(0).minCoeff());
  d.b = nodes.bottomRows(2).colwise().norm().maxCoeff();
  d.D = taylor_deformation(d.a, d.b);
  return d;
}

std::vector<std::string> CapsuleModel::timeseries_columns() const {
  std::vector<std::string> columns = shape_columns();
  for (const char* c : {"D_xy", "theta_xy", "tt_angle", "tt_frequency", "tt_frequency_orbit", "gmres_iterations",
                        "gmres_residual"})
    columns.push_back(c);
  return columns;
}

std::vector<double> CapsuleModel::timeseries_row(double t, const Eigen::VectorXd& state) const {
  const Eigen::Matrix3Xd nodes = as_nodes(state);
  const SurfaceSamples s = sample_surface(mesh_, nodes, triangle_rule(kDiagnosticsOrder));
  const ShapeDiagnostics d = diagnostics_of(nodes, s);
  const std::vector<Eigen::Vector2d> trace = z0_trace(mesh_, nodes);
  const TraceMeasures m = trace_measures(trace);
  const TankTreading tt = tank_treading_.record(t, nodes, trace_centroid(trace));
  std::vector<double> row = shape_row(t, d, {s.x, s.normal, s.weight});
  for (double v : {m.D_xy, m.theta_xy, tt.angle, tt.frequency, tt.orbit_frequency, double(solver_.last_solve().iterations),
                   solver_.last_solve().residual})
    row.push_back(v);
  return row;
}

void CapsuleModel::write_snapshot(const std::filesystem::path& dir, double t, const Eigen::VectorXd& state) const {
  const Eigen::Matrix3Xd nodes = as_nodes(state);
  const std::string stamp = snapshot_stamp(t);
  const std::vector<Eigen::Vector2d> trace = z0_trace(mesh_, nodes);
  write_trace_csv(dir / ("trace_z0_" + stamp + ".csv"), trace);
  const MembraneLoads loads = mechanics_.all_fields(mesh_, nodes);
  write_plane_loads_csv(dir / ("loads_z0_" + stamp + ".csv"), nodes, loads, trace_nodes_,
                        trace_centroid(trace));
  if (!params_.vtk) return;
  // The velocity and the traction jump that drives it (smoothed, with load_smoothing) from evaluate().
  const CapsuleEvaluation ev = evaluate(state);
  const int n = mesh_.node_count();
  auto vector_field = [&](std::string name, const Eigen::Matrix3Xd& v) {
    return NodeField{std::move(name), 3, std::vector<double>(v.data(), v.data() + v.size())};
  };
  NodeField kappa{"mean_curvature", 1, std::vector<double>(loads.kappa_m.data(), loads.kappa_m.data() + n)};
  NodeField tensions{"principal_tensions", 3, std::vector<double>(3 * n, 0.0)};
  for (int i = 0; i < n; ++i) {
    tensions.values[3 * i] = loads.principal_tensions(0, i);
    tensions.values[3 * i + 1] = loads.principal_tensions(1, i);
  }
  write_vtu(dir / ("capsule_" + stamp + ".vtu"), mesh_, nodes,
            {vector_field("velocity", ev.velocity), vector_field("traction_jump", ev.loads.df),
             vector_field("transverse_shear", loads.q), vector_field("normal", loads.normals), kappa, tensions},
            t);
  write_snapshot_collection(dir, "capsule");
}

// ---- Checkpoints and checks of the time loop ------------------------------------------------

ModelHistory CapsuleModel::save_history() const {
  ModelHistory h;
  solver_.save(h);
  tank_treading_.save(h);
  return h;
}

void CapsuleModel::restore_history(const ModelHistory& history) {
  solver_.restore(history, mesh_, symmetry_);
  tank_treading_.restore(history);
}

std::string CapsuleModel::state_trouble(const Eigen::VectorXd& state) const {
  const Eigen::Matrix3Xd nodes = as_nodes(state);
  const int E = mesh_.element_count();
  const auto degenerate = [&](int e, int k) {
    return !(signed_area_element(element_nodes(mesh_, nodes, e), k) > kMinAreaRatio * initial_area_elements_[e][k]);
  };
  // Checked in parallel; the first degenerate element (by index) is reported, as in a serial scan.
  int first = E;
#pragma omp parallel for schedule(static) reduction(min : first)
  for (int e = 0; e < E; ++e)
    for (int k = 0; k < 6; ++k)
      if (degenerate(e, k)) first = std::min(first, e);  // NaN is degenerate too
  if (first == E) return "";
  const Eigen::Matrix<double, 3, 6> X = element_nodes(mesh_, nodes, first);
  for (int k = 0; k < 6; ++k) {
    const double h = signed_area_element(X, k), h0 = initial_area_elements_[first][k];
    if (h > kMinAreaRatio * h0) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "degenerate element: element %d at its local node %d (mesh node %d) has area element %.3g, "
                  "%.3g times its initial value",
                  first, k, mesh_.elements[first][k], h, h / h0);
    return buf;
  }
  return "";
}

std::string CapsuleModel::evaluation_trouble() const {
  if (!refusal_.empty()) return refusal_;
  const bool gmres = params_.discretization.linear_solver == LinearSolverKind::gmres;
  return solve_trouble(solver_.last_solve(), gmres ? "GMRES" : "successive substitution");
}

}  // namespace bendcap::threed
