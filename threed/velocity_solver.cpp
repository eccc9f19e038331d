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
  // the targets (carried to all nodes), from rhs plus the secant guess of the correction K u.
  const double c = equation_.double_layer_factor();
  const auto K = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    const Eigen::Matrix3Xd Av = layers.double_layer(symmetry.to_all_nodes(Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, T)));
    return c * Eigen::Map<const Eigen::VectorXd>(Av.data(), Av.size());
  };
  const Eigen::Matrix3Xd rhs = equation_.right_hand_side(u_inf, S);
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), rhs.size());
  Eigen::VectorXd u = initial_guess(nodes, b);
  if (linear_solver_ == LinearSolverKind::successive_substitution) {
    out.solve = successive_substitution(K, b, u);
  } else {
    out.solve = gmres([&K](const Eigen::VectorXd& v) -> Eigen::VectorXd { return v - K(v); }, b, u,
                      GmresOptions{.tolerance = kTolerance});
  }
  lap(out.timings.solve);
  previous_correction_ = std::move(last_correction_);
  previous_nodes_ = std::move(last_nodes_);
  last_correction_ = u - b;
  last_nodes_ = nodes;
  last_solve_ = out.solve;
  out.at_targets = Eigen::Map<const Eigen::Matrix3Xd>(u.data(), 3, T);
  return out;
}

Eigen::VectorXd VelocitySolver::initial_guess(const Eigen::Matrix3Xd& nodes, const Eigen::Ref<const Eigen::VectorXd>& rhs) const {
  const Eigen::Index size = rhs.size();
  if (last_correction_.size() != size) return rhs;
  if (previous_correction_.size() != size || last_nodes_.cols() != nodes.cols() || previous_nodes_.cols() != nodes.cols())
    return rhs + last_correction_;
  const Eigen::Matrix3Xd step = last_nodes_ - previous_nodes_;
  const double step_squared = step.squaredNorm();
  if (step_squared == 0.0) return rhs + last_correction_;
  const double s = (nodes - last_nodes_).cwiseProduct(step).sum() / step_squared;
  return rhs + last_correction_ + s * (last_correction_ - previous_correction_);
}

namespace {

/// The coefficients of a vector or matrix, column by column.
template <class Dense>
std::vector<double> as_list(const Dense& m) {
  return {m.data(), m.data() + m.size()};
}

}  // namespace

void VelocitySolver::save(ModelHistory& h) const {
  h["last_correction"] = as_list(last_correction_);
  h["last_nodes"] = as_list(last_nodes_);
  h["previous_correction"] = as_list(previous_correction_);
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
  const std::vector<double>& solve = entry("last_solve");
  if (solve.size() != 3) throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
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
  last_solve_ = {static_cast<int>(solve[0]), solve[1], solve[2] != 0.0};
  // Without the corrections (a checkpoint of an earlier version, which kept whole solutions) the
  // first solve starts from its right-hand side, as the run's first did.
  const std::size_t unknowns = 3 * symmetry.targets().size();
  const auto vector_of = [](std::span<const double> v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  last_correction_ = vector_of(optional_entry("last_correction", unknowns));
  previous_correction_ = vector_of(optional_entry("previous_correction", unknowns));
  last_nodes_ = nodes_of(optional_entry("last_nodes", n));
  previous_nodes_ = nodes_of(optional_entry("previous_nodes", n));
}

}  // namespace bendcap::threed
