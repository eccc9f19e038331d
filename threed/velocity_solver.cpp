#include "threed/velocity_solver.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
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
  // the targets (carried to all nodes), from rhs plus the extrapolated correction K u (initial_guess).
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
  // A state solved again replaces its entry: two equal states would make a step of zero.
  if (!past_.empty() && past_.front().nodes.cols() == nodes.cols() && past_.front().nodes == nodes) past_.pop_front();
  past_.push_front({nodes, u - b});
  if (past_.size() > kGuessSolves) past_.pop_back();
  last_solve_ = out.solve;
  out.at_targets = Eigen::Map<const Eigen::Matrix3Xd>(u.data(), 3, T);
  return out;
}

Eigen::VectorXd VelocitySolver::initial_guess(const Eigen::Matrix3Xd& nodes, const Eigen::Ref<const Eigen::VectorXd>& rhs) const {
  if (past_.empty() || past_.front().correction.size() != rhs.size() || past_.front().nodes.cols() != nodes.cols())
    return rhs;
  const int m = static_cast<int>(past_.size()) - 1;
  const auto flat = [](const Eigen::Matrix3Xd& x) { return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()); };
  Eigen::MatrixXd D(nodes.size(), m);
  for (int j = 0; j < m; ++j) D.col(j) = flat(past_[j].nodes) - flat(past_[j + 1].nodes);
  // The normal equations, each diagonal entry raised by a relative 1e-10: nearly parallel steps
  // then give bounded coefficients (LDLT zeroes the part of a vanishing pivot).
  Eigen::MatrixXd gram = D.transpose() * D;
  gram.diagonal() *= 1.0 + 1e-10;
  const Eigen::VectorXd a = gram.ldlt().solve(D.transpose() * (flat(nodes) - flat(past_.front().nodes)));
  Eigen::VectorXd w = past_.front().correction;
  for (int j = 0; j < m; ++j) w += a(j) * (past_[j].correction - past_[j + 1].correction);
  return rhs + w;
}

void VelocitySolver::save(ModelHistory& h) const {
  std::vector<double>& guess_nodes = h["guess_nodes"];
  std::vector<double>& guess_corrections = h["guess_corrections"];
  guess_nodes.clear(), guess_corrections.clear();
  for (const PastSolve& past : past_) {
    guess_nodes.insert(guess_nodes.end(), past.nodes.data(), past.nodes.data() + past.nodes.size());
    guess_corrections.insert(guess_corrections.end(), past.correction.data(),
                             past.correction.data() + past.correction.size());
  }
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
  // Without the past solves (a checkpoint of an earlier version, which kept two under other names)
  // the first solve starts from its right-hand side, as the run's first did.
  const std::size_t unknowns = 3 * symmetry.targets().size();
  past_.clear();
  const auto nodes_it = history.find("guess_nodes"), corrections_it = history.find("guess_corrections");
  if (nodes_it == history.end() || corrections_it == history.end()) return;
  const std::vector<double>& guess_nodes = nodes_it->second;
  const std::vector<double>& guess_corrections = corrections_it->second;
  const std::size_t solves = guess_nodes.size() / n;
  if (guess_nodes.size() != solves * n || guess_corrections.size() != solves * unknowns)
    throw CheckpointError("the checkpoint's 3D model history does not fit this mesh");
  for (std::size_t k = 0; k < std::min<std::size_t>(solves, kGuessSolves); ++k)
    past_.push_back({nodes_of(std::span(guess_nodes).subspan(k * n, n)),
                     Eigen::Map<const Eigen::VectorXd>(guess_corrections.data() + k * unknowns,
                                                       static_cast<Eigen::Index>(unknowns))});
}

}  // namespace bendcap::threed
