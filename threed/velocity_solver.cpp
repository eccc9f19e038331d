#include "threed/velocity_solver.hpp"

#include <chrono>
#include <span>

#include "common/imposed_flow.hpp"
#include "threed/successive_substitution.hpp"

namespace bendcap::threed {

VelocitySolver::VelocitySolver(const TriangleMesh& mesh, const Params& params)
    : equation_{params.fluid.viscosity, params.fluid.viscosity_ratio},
      flow_(params.flow),
      linear_solver_(params.discretization.linear_solver),
      integral_(mesh, BoundaryIntegral::kDefaultRegularOrder, params.discretization.quadrature_points) {}

VelocitySolver::Outcome VelocitySolver::solve(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& df,
                                              const MirrorSymmetry& symmetry) {
  using clock = std::chrono::steady_clock;
  clock::time_point tick = clock::now();
  const auto lap = [&tick](double& seconds) {
    const clock::time_point now = clock::now();
    seconds = std::chrono::duration<double>(now - tick).count();
    tick = now;
  };
  Outcome out;
  const std::vector<int>& targets = symmetry.targets();
  const int T = static_cast<int>(targets.size());
  Eigen::Matrix3Xd u_inf(3, T);
  for (int t = 0; t < T; ++t) u_inf.col(t) = imposed_velocity(flow_, nodes.col(targets[t]));
  if (layers_)
    layers_->update(nodes);
  else
    layers_.emplace(integral_.at(nodes, targets));
  const LayerPotentials& layers = *layers_;
  lap(out.timings.quadrature);
  if (!layers.within_budget()) {
    out.refusal = "velocity evaluation refused: the state needs more than " +
                  std::to_string(LayerPotentials::kMaxPointsPerTarget) +
                  " near-singular quadrature points a node (a distorted mesh)";
    return out;
  }
  const Eigen::Matrix3Xd S = layers.single_layer(df);
  lap(out.timings.single_layer);
  if (equation_.explicit_velocity()) {
    out.at_targets = equation_.single_layer_velocity(u_inf, S);  // eq. (2.2), lambda = 1
    return out;
  }
  // Eq. (2.2), (I - K) u = rhs, with the double layer A of K applied matrix-free to the velocity at
  // the targets (carried to all nodes), from the secant initial guess.
  const double c = equation_.double_layer_factor();
  const auto K = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    const Eigen::Matrix3Xd Av = layers.double_layer(symmetry.to_all_nodes(Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, T)));
    return c * Eigen::Map<const Eigen::VectorXd>(Av.data(), Av.size());
  };
  const Eigen::Matrix3Xd rhs = equation_.right_hand_side(u_inf, S);
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), rhs.size());
  Eigen::VectorXd u = initial_guess(nodes, 3 * T);
  if (linear_solver_ == LinearSolverKind::successive_substitution) {
    out.solve = successive_substitution(K, b, u);
  } else {
    out.solve = gmres([&K](const Eigen::VectorXd& v) -> Eigen::VectorXd { return v - K(v); }, b, u,
                      GmresOptions{.tolerance = kTolerance});
  }
  lap(out.timings.solve);
  previous_velocity_ = std::move(last_velocity_);
  previous_nodes_ = std::move(last_nodes_);
  last_velocity_ = u;
  last_nodes_ = nodes;
  last_solve_ = out.solve;
  out.at_targets = Eigen::Map<const Eigen::Matrix3Xd>(u.data(), 3, T);
  return out;
}

Eigen::VectorXd VelocitySolver::initial_guess(const Eigen::Matrix3Xd& nodes, Eigen::Index size) const {
  if (last_velocity_.size() != size) return Eigen::VectorXd::Zero(size);
  if (previous_velocity_.size() != size || last_nodes_.cols() != nodes.cols() || previous_nodes_.cols() != nodes.cols())
    return last_velocity_;
  const Eigen::Matrix3Xd step = last_nodes_ - previous_nodes_;
  const double step_squared = step.squaredNorm();
  if (step_squared == 0.0) return last_velocity_;
  const double s = (nodes - last_nodes_).cwiseProduct(step).sum() / step_squared;
  return last_velocity_ + s * (last_velocity_ - previous_velocity_);
}

namespace {

/// The coefficients of a vector or matrix, column by column.
template <class Dense>
std::vector<double> as_list(const Dense& m) {
  return {m.data(), m.data() + m.size()};
}

}  // namespace

void VelocitySolver::save(ModelHistory& h) const {
  h["last_velocity"] = as_list(last_velocity_);
  h["last_nodes"] = as_list(last_nodes_);
  h["previous_velocity"] = as_list(previous_velocity_);
  h["previous_nodes"] = as_list(previous_nodes_);
  h["last_solve"] = {double(last_solve_.iterations), last_solve_.residual, last_solve_.converged ? 1.0 : 0.0};
  // The state the quadrature layout was built for: a restart rebuilds it there (LayerPotentials::update).
  std::vector<double>& layout = h["quadrature_layout_nodes"];
  if (layers_) layout.assign(layers_->layout_nodes().data(), layers_->layout_nodes().data() + layers_->layout_nodes().size());
}

void VelocitySolver::restore(const ModelHistory& history, const TriangleMesh& mesh, const MirrorSymmetry& symmetry) {
  const auto entry = [&](const std::string& name) -> const std::vector<double>& {
    const auto it = history.find(name);
    if (it == history.end()) throw CheckpointError("the checkpoint holds no 3D model history '" + name + "'");
    return it->second;
  };
  const std::vector<double>& u = entry("last_velocity");
  const std::vector<double>& solve = entry("last_solve");
  if ((!u.empty() && u.size() != 3 * symmetry.targets().size()) || solve.size() != 3) {
    throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
  }
  // Entries that checkpoints of earlier versions lack: empty then, and what they hold is rebuilt.
  const auto optional_entry = [&](const std::string& name, std::size_t size) -> std::span<const double> {
    const auto it = history.find(name);
    if (it == history.end() || it->second.empty()) return {};
    if (it->second.size() != size) throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
    return it->second;
  };
  const std::size_t n = 3 * static_cast<std::size_t>(mesh.node_count());
  const auto nodes_of = [](std::span<const double> v) {
    return Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, static_cast<Eigen::Index>(v.size() / 3));
  };
  // Without the layout the first evaluation builds one.
  if (const std::span<const double> layout = optional_entry("quadrature_layout_nodes", n); !layout.empty())
    layers_.emplace(integral_.at(nodes_of(layout), symmetry.targets()));
  last_velocity_ = Eigen::Map<const Eigen::VectorXd>(u.data(), static_cast<Eigen::Index>(u.size()));
  last_solve_ = {static_cast<int>(solve[0]), solve[1], solve[2] != 0.0};
  // Without the secant's states and earlier solution the first solve starts from the last velocity.
  last_nodes_ = nodes_of(optional_entry("last_nodes", n));
  previous_nodes_ = nodes_of(optional_entry("previous_nodes", n));
  const std::span<const double> u0 = optional_entry("previous_velocity", u.size());
  previous_velocity_ = Eigen::Map<const Eigen::VectorXd>(u0.data(), static_cast<Eigen::Index>(u0.size()));
}

}  // namespace bendcap::threed
