#include "axisym/boundary_integral.hpp"

#include <cmath>
#include <numbers>

#include "common/ring_kernels.hpp"

namespace bendcap::axisym {
namespace {

constexpr int kNearSubdivisions = 4;

Eigen::Vector2d point(const SourcePoints& s, int p) { return {s.x(p), s.sigma(p)}; }
Eigen::Vector2d normal(const SourcePoints& s, int p) { return {s.n_x(p), s.n_sigma(p)}; }

}  // namespace

BoundaryIntegral::BoundaryIntegral(const MeridianBasis& basis, int points_per_element)
    : N_(basis.intervals()),
      element_angle_(basis.theta(1) - basis.theta(0)),
      coarse_(gauss_points(basis, points_per_element, 1)),
      fine_(gauss_points(basis, points_per_element, kNearSubdivisions)),
      log_start_(log_points(basis, points_per_element, true)),
      log_end_(log_points(basis, points_per_element, false)) {}

BoundaryIntegral::Treatment BoundaryIntegral::treatment(int i, int e, const Eigen::VectorXd& x,
                                                        const Eigen::VectorXd& sigma) const {
  if (e == i || e == i - 1) return Treatment::holds_target;
  const Eigen::Vector2d target(x(i), sigma(i));
  const Eigen::Vector2d a(x(e), sigma(e)), b(x(e + 1), sigma(e + 1));
  const double length = (b - a).norm();
  const double distance = std::min({(target - a).norm(), (target - b).norm(), (target - 0.5 * (a + b)).norm()});
  return distance < length ? Treatment::near : Treatment::far;
}

Eigen::VectorXd BoundaryIntegral::single_layer(const Eigen::VectorXd& x, const Eigen::VectorXd& sigma,
                                               const Eigen::VectorXd& df_x, const Eigen::VectorXd& df_sigma) const {
  const int n = N_ + 1;
  const SourcePoints coarse = source_points(coarse_, x, sigma);
  const SourcePoints fine = source_points(fine_, x, sigma);
  // Force density per unit theta, f ds/dtheta, at the points of each set.
  auto density = [&](const PointSet& set, const Eigen::VectorXd& s_t) {
    Eigen::MatrixXd g(set.size(), 2);
    g.col(0) = (set.even * df_x).cwiseProduct(s_t);
    g.col(1) = (set.odd * df_sigma).cwiseProduct(s_t);
    return g;
  };
  const Eigen::MatrixXd g_coarse = density(coarse_, coarse.s_t);
  const Eigen::MatrixXd g_fine = density(fine_, fine.s_t);
  const Eigen::MatrixXd g_log_start = density(log_start_, source_points(log_start_, x, sigma).s_t);
  const Eigen::MatrixXd g_log_end = density(log_end_, source_points(log_end_, x, sigma).s_t);

  Eigen::VectorXd S = Eigen::VectorXd::Zero(2 * n);
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d x0(x(i), sigma(i));
    const bool on_axis = (i == 0 || i == N_);
    const double theta_i = i * element_angle_;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int e = 0; e < N_; ++e) {
      const Treatment how = treatment(i, e, x, sigma);
      if (how == Treatment::far) {
        for (int p = e * coarse_.per_element; p < (e + 1) * coarse_.per_element; ++p)
          sum += coarse_.weight[p] * (ring_single_layer(x0, point(coarse, p)) * g_coarse.row(p).transpose());
        continue;
      }
      const bool subtract_log = (how == Treatment::holds_target) && !on_axis;
      for (int p = e * fine_.per_element; p < (e + 1) * fine_.per_element; ++p) {
        Eigen::Matrix2d M = ring_single_layer(x0, point(fine, p));
        if (subtract_log) M.diagonal().array() -= kRingLogCoefficient * std::log(std::abs(fine_.theta[p] - theta_i));
        sum += fine_.weight[p] * (M * g_fine.row(p).transpose());
      }
      if (!subtract_log) continue;
      // int_e ln|theta - theta_i| g dtheta = ln(dtheta_e) int_e g dtheta - dtheta_e int_0^1 -ln(t) g dt.
      Eigen::Vector2d integral_g = Eigen::Vector2d::Zero();
      for (int p = e * fine_.per_element; p < (e + 1) * fine_.per_element; ++p)
        integral_g += fine_.weight[p] * g_fine.row(p).transpose();
      const PointSet& log_set = (i == e) ? log_start_ : log_end_;
      const Eigen::MatrixXd& g_log = (i == e) ? g_log_start : g_log_end;
      Eigen::Vector2d log_moment = Eigen::Vector2d::Zero();
      for (int p = e * log_set.per_element; p < (e + 1) * log_set.per_element; ++p)
        log_moment += log_set.weight[p] * g_log.row(p).transpose();
      sum += kRingLogCoefficient * (std::log(element_angle_) * integral_g - log_moment);
    }
    S(i) = sum(0);
    S(n + i) = sum(1);
  }
  return S;
}

Eigen::MatrixXd BoundaryIntegral::double_layer_operator(const Eigen::VectorXd& x, const Eigen::VectorXd& sigma) const {
  const int n = N_ + 1;
  const SourcePoints coarse = source_points(coarse_, x, sigma);
  const SourcePoints fine = source_points(fine_, x, sigma);
  // Far field: weights W [2n x 2P] of the coarse points, then A = W * (interpolation to the points).
  const int P = coarse_.size();
  // Row-major: each thread fills whole rows (targets), so threads never share cache lines.
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor W = RowMajor::Zero(2 * n, 2 * P);
  RowMajor A = RowMajor::Zero(2 * n, 2 * n);
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d x0(x(i), sigma(i));
    Eigen::Vector2d translation = Eigen::Vector2d::Zero();  // int D_{a x} dl, for the subtraction of u_x(x_i)
    for (int e = 0; e < N_; ++e) {
      if (treatment(i, e, x, sigma) == Treatment::far) {
        for (int p = e * coarse_.per_element; p < (e + 1) * coarse_.per_element; ++p) {
          const Eigen::Matrix2d D =
              (coarse_.weight[p] * coarse.s_t(p)) * ring_double_layer(x0, point(coarse, p), normal(coarse, p));
          W(i, p) = D(0, 0), W(i, P + p) = D(0, 1), W(n + i, p) = D(1, 0), W(n + i, P + p) = D(1, 1);
          translation += D.col(0);
        }
        continue;
      }
      for (int p = e * fine_.per_element; p < (e + 1) * fine_.per_element; ++p) {
        const Eigen::Matrix2d D = (fine_.weight[p] * fine.s_t(p)) * ring_double_layer(x0, point(fine, p), normal(fine, p));
        for (int a = 0; a < 2; ++a) {
          A.row(a * n + i).head(n) += D(a, 0) * fine_.even.row(p);
          A.row(a * n + i).tail(n) += D(a, 1) * fine_.odd.row(p);
        }
        translation += D.col(0);
      }
    }
    // int D_{a x} (u_x - u_x(x_i)) dl - 4 pi delta_{a x} u_x(x_i): the x-translation identity.
    A(i, i) -= translation(0) + 4.0 * std::numbers::pi;
    A(n + i, i) -= translation(1);
  }
  // Columns [0, P) of W act on u_x at the points (even), [P, 2P) on u_sigma (odd).
  A.leftCols(n).noalias() += W.leftCols(P) * coarse_.even;
  A.rightCols(n).noalias() += W.rightCols(P) * coarse_.odd;
  return Eigen::MatrixXd(A);
}

}  // namespace bendcap::axisym
