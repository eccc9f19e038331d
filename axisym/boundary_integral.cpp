#include "axisym/boundary_integral.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "axisym/ring_kernels.hpp"

namespace bendcap::axisym {
namespace {

constexpr int kNearSubdivisions = 4;

RingSourceView view(const SourcePoints& s) { return {s.x.data(), s.sigma.data(), s.n_x.data(), s.n_sigma.data()}; }

}  // namespace

BoundaryIntegral::BoundaryIntegral(const MeridianBasis& basis, int points_per_element, EllipticIntegrals elliptic)
    : intervals_(basis.intervals()),
      element_angle_(basis.theta(1) - basis.theta(0)),
      elliptic_(elliptic),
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
  const int n = intervals_ + 1;
  const PointSet* const sets[] = {&coarse_, &fine_, &log_start_, &log_end_};
  const std::vector<SourcePoints> at = source_points(sets, x, sigma, &df_x, &df_sigma);
  const SourcePoints &coarse = at[0], &fine = at[1];
  // Force density per unit theta, f ds/dtheta, at the points of each set.
  auto density = [](const SourcePoints& s) {
    Eigen::MatrixXd g(s.s_t.size(), 2);
    g.col(0) = s.df_x.cwiseProduct(s.s_t);
    g.col(1) = s.df_sigma.cwiseProduct(s.s_t);
    return g;
  };
  const Eigen::MatrixXd g_coarse = density(coarse), g_fine = density(fine);
  const Eigen::MatrixXd g_log_start = density(at[2]), g_log_end = density(at[3]);
  // The same with the quadrature weights, for the batch sums.
  const auto weighted = [](const PointSet& set, const Eigen::MatrixXd& g) -> Eigen::MatrixXd {
    return Eigen::Map<const Eigen::VectorXd>(set.weight.data(), set.size()).asDiagonal() * g;
  };
  const Eigen::MatrixXd wg_coarse = weighted(coarse_, g_coarse), wg_fine = weighted(fine_, g_fine);
  const int Q = coarse_.per_element, F = fine_.per_element;

  Eigen::VectorXd S = Eigen::VectorXd::Zero(2 * n);
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d x0(x(i), sigma(i));
    const bool on_axis = (i == 0 || i == intervals_);
    const double theta_i = i * element_angle_;
    // Every element by its coarse points; the near ones then trade them for their fine points.
    Eigen::Vector2d sum = ring_single_layer_sum(x0, view(coarse), wg_coarse.col(0).data(), wg_coarse.col(1).data(), 0,
                                                coarse_.size(), elliptic_);
    for (int e = 0; e < intervals_; ++e) {
      const Treatment how = treatment(i, e, x, sigma);
      if (how == Treatment::far) continue;
      sum -= ring_single_layer_sum(x0, view(coarse), wg_coarse.col(0).data(), wg_coarse.col(1).data(), e * Q, (e + 1) * Q, elliptic_);
      sum += ring_single_layer_sum(x0, view(fine), wg_fine.col(0).data(), wg_fine.col(1).data(), e * F, (e + 1) * F, elliptic_);
      if (how != Treatment::holds_target || on_axis) continue;
      // Off the axis the diagonal of M holds kRingLogCoefficient ln|theta - theta_i| + bounded:
      // subtract the log from the Gauss sum and add its integral back by the log-weighted rule,
      // int_e ln|theta - theta_i| g dtheta = ln(dtheta_e) int_e g dtheta - dtheta_e int_0^1 -ln(t) g dt.
      Eigen::Vector2d log_sum = Eigen::Vector2d::Zero(), integral_g = Eigen::Vector2d::Zero();
      for (int p = e * F; p < (e + 1) * F; ++p) {
        log_sum += std::log(std::abs(fine_.theta[p] - theta_i)) * wg_fine.row(p).transpose();
        integral_g += wg_fine.row(p).transpose();
      }
      const PointSet& log_set = (i == e) ? log_start_ : log_end_;
      const Eigen::MatrixXd& g_log = (i == e) ? g_log_start : g_log_end;
      Eigen::Vector2d log_moment = Eigen::Vector2d::Zero();
      for (int p = e * log_set.per_element; p < (e + 1) * log_set.per_element; ++p)
        log_moment += log_set.weight[p] * g_log.row(p).transpose();
      sum += kRingLogCoefficient * (std::log(element_angle_) * integral_g - log_moment - log_sum);
    }
    S(i) = sum(0);
    S(n + i) = sum(1);
  }
  return S;
}

DoubleLayerOperator BoundaryIntegral::double_layer(const Eigen::VectorXd& x, const Eigen::VectorXd& sigma) const {
  const int n = intervals_ + 1;
  const PointSet* const sets[] = {&coarse_, &fine_};
  const std::vector<SourcePoints> at = source_points(sets, x, sigma);
  const SourcePoints &coarse = at[0], &fine = at[1];
  // Quadrature weight times ds/dtheta at the points.
  const Eigen::VectorXd w_coarse = Eigen::Map<const Eigen::VectorXd>(coarse_.weight.data(), coarse_.size()).cwiseProduct(coarse.s_t);
  const Eigen::VectorXd w_fine = Eigen::Map<const Eigen::VectorXd>(fine_.weight.data(), fine_.size()).cwiseProduct(fine.s_t);
  const int Q = coarse_.per_element, F = fine_.per_element;
  // [Near | Far] (double_layer_operator.hpp): columns [0, 2n) act on the marker values, [2n, 2n + P)
  // on u_x at the coarse points, [2n + P, 2n + 2P) on u_sigma there. Row-major: each thread fills
  // whole rows (targets), so threads never share cache lines.
  const int P = coarse_.size();
  const int far_x = 2 * n, far_sigma = 2 * n + P;  // the first columns of Far on u_x and on u_sigma
  DoubleLayerOperator::RowMajorMatrix M(2 * n, 2 * n + 2 * P);
  M.leftCols(2 * n).setZero();
#pragma omp parallel
  {
    Eigen::Matrix<double, Eigen::Dynamic, 4> D_fine(F, 4);  // columns xx, xs, sx, ss
#pragma omp for schedule(dynamic, 4)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d x0(x(i), sigma(i));
      // Every element by its coarse points; the near ones then trade them for their fine points.
      ring_double_layer_row(x0, view(coarse), w_coarse.data(), 0, P,
                            {&M(i, far_x), &M(i, far_sigma), &M(n + i, far_x), &M(n + i, far_sigma)}, elliptic_);
      Eigen::Vector2d translation = Eigen::Vector2d::Zero();  // int D_{a x} dl, for the subtraction of u_x(x_i)
      for (int e = 0; e < intervals_; ++e) {
        if (treatment(i, e, x, sigma) == Treatment::far) continue;
        for (const int row : {i, n + i})
          M.row(row).segment(far_x + e * Q, Q).setZero(), M.row(row).segment(far_sigma + e * Q, Q).setZero();
        ring_double_layer_row(x0, view(fine), w_fine.data(), e * F, (e + 1) * F,
                              {D_fine.col(0).data(), D_fine.col(1).data(), D_fine.col(2).data(), D_fine.col(3).data()},
                              elliptic_);
        const auto even = fine_.even.middleRows(e * F, F), odd = fine_.odd.middleRows(e * F, F);
        M.row(i).head(n).noalias() += D_fine.col(0).transpose() * even;
        M.row(i).segment(n, n).noalias() += D_fine.col(1).transpose() * odd;
        M.row(n + i).head(n).noalias() += D_fine.col(2).transpose() * even;
        M.row(n + i).segment(n, n).noalias() += D_fine.col(3).transpose() * odd;
        translation += Eigen::Vector2d(D_fine.col(0).sum(), D_fine.col(2).sum());
      }
      translation += Eigen::Vector2d(M.row(i).segment(far_x, P).sum(), M.row(n + i).segment(far_x, P).sum());
      // int D_{a x} (u_x - u_x(x_i)) dl - 4 pi delta_{a x} u_x(x_i): the x-translation identity.
      M(i, i) -= translation(0) + 4.0 * std::numbers::pi;
      M(n + i, i) -= translation(1);
    }
  }
  return DoubleLayerOperator(std::move(M), coarse_.even, coarse_.odd);
}

}  // namespace bendcap::axisym
