#include "threed/stiffness_multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bendcap::threed {
namespace {

// The step of the one-sided difference K v = (load(a + eps v) - load(a)) / eps: sqrt of the
// rounding error relative to the state, as the rkc power method's.
double difference_step(const Eigen::MatrixXd& state, const Eigen::MatrixXd& v) {
  return 1e-7 * std::max(1.0, state.norm()) / v.norm();
}

// The series of degree `degree` in the leading rows of the coefficients c (truncation) or padded
// with zeros (prolongation): coefficient k = l^2 + l + m in both.
Eigen::MatrixXd to_degree(const Eigen::MatrixXd& c, int degree) {
  const Eigen::Index rows = (degree + 1) * (degree + 1);
  if (rows <= c.rows()) return c.topRows(rows);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(rows, c.cols());
  out.topRows(c.rows()) = c;
  return out;
}

}  // namespace

StiffnessMultigrid::StiffnessMultigrid(const SpectralMechanics& fine, const MembraneLaw& membrane,
                                       const BendingLaw& bending, double mobility)
    : fine_(fine), membrane_(membrane), bending_(bending) {
  if (!(mobility > 0.0)) throw std::invalid_argument("the multigrid's mobility scale must be > 0");
  for (int degree = fine.degree();; degree /= 2) {
    if (degree < fine.degree()) coarse_.push_back(fine.series().truncated(degree));
    Level level{degree < fine.degree() ? coarse_.back() : fine.series(), Eigen::VectorXd((degree + 1) * (degree + 1)), {},
                {}, 0.0};
    // S_k per coefficient: -mobility / (2l + 1), l >= 1; -2 mobility / 3 at l = 0.
    for (int l = 0; l <= degree; ++l)
      level.mobility.segment(l * l, 2 * l + 1).setConstant(l == 0 ? -2.0 * mobility / 3.0 : -mobility / (2 * l + 1));
    levels_.push_back(std::move(level));
    if (degree <= kCoarsestDegree) break;
  }
}

std::vector<int> StiffnessMultigrid::degrees() const {
  std::vector<int> out;
  for (const Level& level : levels_) out.push_back(level.mechanics.degree());
  return out;
}

Eigen::MatrixXd StiffnessMultigrid::stage_product(int k, const Eigen::MatrixXd& v) const {
  const Level& level = levels_[k];
  if (v.norm() == 0.0) return v;
  const double eps = difference_step(level.state, v);
  const Eigen::MatrixXd moved = level.state + eps * v;
  const Eigen::MatrixXd Kv =
      (level.mechanics.series(moved, membrane_, bending_, SeriesMechanics::Fields::load) - level.load) / eps;
  return v - gamma_dt_ * (level.mobility.asDiagonal() * Kv);
}

void StiffnessMultigrid::prepare(const Eigen::Matrix3Xd& nodes, double gamma_dt) {
  gamma_dt_ = gamma_dt;
  const Eigen::MatrixXd state = fine_.fit(nodes);
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& level = levels_[k];
    level.state = to_degree(state, level.mechanics.degree());
    level.load = level.mechanics.series(level.state, membrane_, bending_, SeriesMechanics::Fields::load);
    if (k + 1 == levels_.size()) break;  // the coarsest level is solved, not smoothed
    // Power iteration on M_k - I from a fixed start spread over all coefficients.
    Eigen::MatrixXd v = Eigen::VectorXd::LinSpaced(level.state.size(), 1.0, 2.0 * level.state.size())
                            .array().sin().matrix().reshaped(level.state.rows(), 3);
    v /= v.norm();
    level.rho = 0.0;
    for (int it = 0; it < kPowerIterations; ++it) {
      const Eigen::MatrixXd w = stage_product(static_cast<int>(k), v) - v;
      const double norm = w.norm();
      if (!(norm > 0.0)) break;
      level.rho = std::max(level.rho, norm);
      v = w / norm;
    }
  }
  // The coarsest level's M, column by column.
  const int last = static_cast<int>(levels_.size()) - 1;
  const Eigen::Index rows = levels_[last].state.rows(), size = levels_[last].state.size();
  Eigen::MatrixXd M(size, size);
  for (Eigen::Index j = 0; j < size; ++j) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(rows, 3);
    e(j % rows, j / rows) = 1.0;
    M.col(j) = stage_product(last, e).reshaped();
  }
  coarsest_.compute(M);
}

void StiffnessMultigrid::smooth(int k, Eigen::MatrixXd& z, Eigen::MatrixXd& residual, bool keep_residual) const {
  // Chebyshev iteration (Saad 2003, Alg. 12.1) on the interval [alpha, beta] of M_k's real spectrum.
  const double rho = levels_[k].rho;
  const double alpha = 1.0 + 0.02 * rho, beta = 1.0 + 1.1 * rho;
  const double theta = 0.5 * (beta + alpha), delta = 0.5 * (beta - alpha), sigma = theta / delta;
  double rho_old = 1.0 / sigma;
  Eigen::MatrixXd d = residual / theta;
  for (int step = 0; step < kSmoothingSteps; ++step) {
    z += d;
    const bool last = step + 1 == kSmoothingSteps;
    if (last && !keep_residual) break;
    residual -= stage_product(k, d);
    if (last) break;
    const double rho_new = 1.0 / (2.0 * sigma - rho_old);
    d = (rho_new * rho_old) * d + (2.0 * rho_new / delta) * residual;
    rho_old = rho_new;
  }
}

Eigen::MatrixXd StiffnessMultigrid::cycle(int k, const Eigen::MatrixXd& r) const {
  const int last = static_cast<int>(levels_.size()) - 1;
  if (k == last) {
    const Eigen::VectorXd z = coarsest_.solve(r.reshaped());
    return z.reshaped(r.rows(), 3);
  }
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(r.rows(), 3), residual = r;
  smooth(k, z, residual, true);
  const int coarse = levels_[k + 1].mechanics.degree(), degree = levels_[k].mechanics.degree();
  z += to_degree(cycle(k + 1, to_degree(residual, coarse)), degree);
  residual = r - stage_product(k, z);
  smooth(k, z, residual, false);
  return z;
}

Eigen::MatrixXd StiffnessMultigrid::cycle(const Eigen::MatrixXd& r) const {
  if (r.rows() != levels_[0].state.rows() || r.cols() != 3)
    throw std::invalid_argument("StiffnessMultigrid::cycle: the series must have (L + 1)^2 x 3 coefficients");
  return cycle(0, r);
}

Eigen::VectorXd StiffnessMultigrid::apply(const Eigen::VectorXd& r) const {
  const Eigen::Map<const Eigen::Matrix3Xd> nodes(r.data(), 3, r.size() / 3);
  const Eigen::MatrixXd series = fine_.fit(nodes);
  // P r = r + B (cycle(F r) - F r): B the series at the nodes, F the fit.
  const Eigen::MatrixXd correction = fine_.at_nodes(cycle(0, series) - series);
  Eigen::VectorXd out = r;
  Eigen::Map<Eigen::Matrix3Xd>(out.data(), 3, out.size() / 3) += correction.transpose();
  return out;
}

}  // namespace bendcap::threed
