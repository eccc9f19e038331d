#include "threed/capsule_model.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "common/imposed_flow.hpp"
#include "common/output.hpp"
#include "common/velocity_equation.hpp"
#include "common/timeseries_columns.hpp"
#include "threed/plane_loads.hpp"
#include "threed/plane_trace.hpp"
#include "threed/successive_substitution.hpp"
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

CapsuleModel::CapsuleModel(const RunParams& params)
    : params_(params),
      mesh_(capsule_mesh(params.shape, params.discretization.level)),
      integral_(mesh_, BoundaryIntegral::kDefaultRegularOrder, params.discretization.quadrature_points),
      mechanics_(mesh_, params),
      symmetry_(mesh_, params.discretization.symmetry == SymmetryKind::z0),
      trace_nodes_(nodes_on_plane_z0(mesh_)),
      tank_treading_(mesh_, trace_nodes_, params.flow.rate, params.flow.kind == FlowKind::simple_shear) {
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
  const int T = static_cast<int>(symmetry_.targets().size());
  CapsuleEvaluation out;
  using clock = std::chrono::steady_clock;
  clock::time_point tick = clock::now();
  const auto lap = [&tick](double& seconds) {
    const clock::time_point now = clock::now();
    seconds = std::chrono::duration<double>(now - tick).count();
    tick = now;
  };
  // A stage of an unstable step can hand over a non-finite or folded state: refuse it rather than
  // integrate over it (the time loop reports why, with the last good state).
  refusal_.clear();
  if (!state.allFinite()) return refused("velocity evaluation refused: a stage state is not finite");
  if (const std::string folded = state_trouble(state); !folded.empty())
    return refused("velocity evaluation refused at a stage state: " + folded);
  out.loads = mechanics_.traction_jump(mesh_, nodes);
  lap(out.timings.loads);
  const VelocityEquation equation{params_.fluid.viscosity, params_.fluid.viscosity_ratio};
  Eigen::Matrix3Xd u_inf(3, T);
  for (int t = 0; t < T; ++t) u_inf.col(t) = imposed_velocity(params_.flow, nodes.col(symmetry_.targets()[t]));
  if (layers_)
    layers_->update(nodes);
  else
    layers_.emplace(integral_.at(nodes, symmetry_.targets()));
  const LayerPotentials& layers = *layers_;
  lap(out.timings.quadrature);
  if (!layers.within_budget())
    return refused("velocity evaluation refused: the state needs more than " +
                   std::to_string(LayerPotentials::kMaxPointsPerTarget) +
                   " near-singular quadrature points a node (a distorted mesh)");
  const Eigen::Matrix3Xd S = layers.single_layer(out.loads.df);
  lap(out.timings.single_layer);
  if (equation.explicit_velocity()) {
    out.velocity = symmetry_.node_velocities(equation.single_layer_velocity(u_inf, S));  // eq. (2.2), lambda = 1
    return out;
  }
  // Eq. (2.2), (I - K) u = rhs, with the double layer A of K applied matrix-free to the velocity at
  // the targets (carried to all nodes), from the last velocity as initial guess.
  const double c = equation.double_layer_factor();
  const auto K = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    const Eigen::Matrix3Xd Av = layers.double_layer(symmetry_.to_all_nodes(Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, T)));
    return c * Eigen::Map<const Eigen::VectorXd>(Av.data(), Av.size());
  };
  const Eigen::Matrix3Xd rhs = equation.right_hand_side(u_inf, S);
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), rhs.size());
  Eigen::VectorXd u = last_velocity_.size() == 3 * T ? last_velocity_ : Eigen::VectorXd::Zero(3 * T);
  if (params_.discretization.linear_solver == LinearSolverKind::successive_substitution) {
    out.solve = successive_substitution(K, b, u);
  } else {
    out.solve = gmres([&K](const Eigen::VectorXd& v) -> Eigen::VectorXd { return v - K(v); }, b, u);
  }
  lap(out.timings.solve);
  last_velocity_ = u;
  last_solve_ = out.solve;
  out.velocity = symmetry_.node_velocities(Eigen::Map<const Eigen::Matrix3Xd>(u.data(), 3, T));
  return out;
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
  ShapeDiagnostics d;
  d.volume = enclosed_volume(mesh_, nodes);
  d.area = surface_area(mesh_, nodes);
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
  const ShapeDiagnostics d = diagnostics(state);
  const Eigen::Matrix3Xd nodes = as_nodes(state);
  const std::vector<Eigen::Vector2d> trace = z0_trace(mesh_, nodes);
  const TraceMeasures m = trace_measures(trace);
  const TankTreading tt = tank_treading_.record(t, nodes, trace_centroid(trace));
  const SurfaceSamples s = sample_surface(mesh_, nodes, triangle_rule(5));
  std::vector<double> row = shape_row(t, d, {s.x, s.normal, s.weight});
  for (double v : {m.D_xy, m.theta_xy, tt.angle, tt.frequency, tt.orbit_frequency, double(last_solve_.iterations),
                   last_solve_.residual})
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
  if (!params_.output.vtk) return;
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
  h["last_velocity"] = std::vector<double>(last_velocity_.data(), last_velocity_.data() + last_velocity_.size());
  h["last_solve"] = {double(last_solve_.iterations), last_solve_.residual, last_solve_.converged ? 1.0 : 0.0};
  tank_treading_.save(h);
  // The state the quadrature layout was built for: a restart rebuilds it there (LayerPotentials::update).
  std::vector<double>& layout = h["quadrature_layout_nodes"];
  if (layers_) layout.assign(layers_->layout_nodes().data(), layers_->layout_nodes().data() + layers_->layout_nodes().size());
  return h;
}

void CapsuleModel::restore_history(const ModelHistory& history) {
  const auto entry = [&](const std::string& name) -> const std::vector<double>& {
    const auto it = history.find(name);
    if (it == history.end()) throw CheckpointError("the checkpoint holds no 3D model history '" + name + "'");
    return it->second;
  };
  const std::vector<double>& u = entry("last_velocity");
  const std::vector<double>& solve = entry("last_solve");
  if ((!u.empty() && u.size() != 3 * symmetry_.targets().size()) || solve.size() != 3) {
    throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
  }
  tank_treading_.restore(history);
  // Checkpoints written before the layout was kept have none: the first evaluation builds one.
  const auto layout = history.find("quadrature_layout_nodes");
  if (layout != history.end() && !layout->second.empty()) {
    if (layout->second.size() != 3 * static_cast<size_t>(mesh_.node_count()))
      throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
    layers_.emplace(integral_.at(Eigen::Map<const Eigen::Matrix3Xd>(layout->second.data(), 3, mesh_.node_count()), symmetry_.targets()));
  }
  last_velocity_ = Eigen::Map<const Eigen::VectorXd>(u.data(), static_cast<Eigen::Index>(u.size()));
  last_solve_ = {static_cast<int>(solve[0]), solve[1], solve[2] != 0.0};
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
  if (last_solve_.converged) return "";
  const bool gmres = params_.discretization.linear_solver == LinearSolverKind::gmres;
  return std::string("linear solve failed: ") + (gmres ? "GMRES" : "successive substitution") +
         " did not converge for eq. (2.2) (" + std::to_string(last_solve_.iterations) + " iterations, residual " +
         std::to_string(last_solve_.residual) + ")";
}

}  // namespace bendcap::threed
