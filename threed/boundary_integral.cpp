#include "threed/boundary_integral.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/stokes_green.hpp"

namespace bendcap::threed {
namespace {

using RowShape = Eigen::Matrix<double, 1, 6>;  // shape-function values at a point

// The regular rule integrates an element, or a piece of one, whose distance from the target is at
// least kFarRatio times its size; nearer pieces are split in four, at most kMaxSplits times. On the
// 1:2:3 ellipsoid (levels 2 and 4) the worst absolute error of int K dS over a near element is
// 2e-6 with ratio 2 (~130 points per element), 2e-4 with ratio 1 (~40 points); a polar rule
// centred on the element's node nearest to the target gave 2.5e-3 with ~150 points.
constexpr double kFarRatio = 2.0;
constexpr int kMaxSplits = 8;

/// A triangle in the (xi, eta) plane: a piece of an element's parameter domain.
using Corners = std::array<Eigen::Vector2d, 3>;

/// Whether the target x0 is far from a (piece of an) element with corners a, b, c and centroid m:
/// at least kFarRatio times its longest chord away from all four.
bool is_far(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& m,
            const Eigen::Vector3d& x0) {
  const double size = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  const double distance = std::min({(a - x0).norm(), (b - x0).norm(), (c - x0).norm(), (m - x0).norm()});
  return distance >= kFarRatio * size;
}

/// The position of the element X at the local point xi.
Eigen::Vector3d position(const Eigen::Matrix<double, 3, 6>& X, const Eigen::Vector2d& xi) {
  return X * shape_functions(xi(0), xi(1)).row(0).transpose();
}

/// The polar rule of element X centred on its local node k, in the metric J^T J = L^T L of the
/// element map there (L: the upper Cholesky factor).
TriangleRule element_polar_rule(const Eigen::Matrix<double, 3, 6>& X, int k, int points) {
  const Eigen::Vector2d centre(kLocalNodeCoordinates[k][0], kLocalNodeCoordinates[k][1]);
  const SurfacePoint p = surface_point(X, centre(0), centre(1));
  Eigen::Matrix2d metric;
  metric << p.x_xi.squaredNorm(), p.x_xi.dot(p.x_eta), p.x_xi.dot(p.x_eta), p.x_eta.squaredNorm();
  return polar_triangle_rule(centre, metric.llt().matrixU(), points);
}

}  // namespace

BoundaryIntegral::BoundaryIntegral(const TriangleMesh& mesh, int regular_order, int singular_points)
    : mesh_(mesh), regular_rule_(triangle_rule(regular_order)), singular_points_(singular_points) {
  if (singular_points < 1)
    throw std::invalid_argument("BoundaryIntegral: singular_points must be >= 1 (got " +
                                std::to_string(singular_points) + ")");
  for (int q = 0; q < regular_rule_.size(); ++q)
    regular_values_.push_back(shape_functions(regular_rule_.xi[q], regular_rule_.eta[q]).row(0));
}

template <class Visit>
void BoundaryIntegral::for_each_source_point(int i, const Eigen::Matrix3Xd& nodes, const SurfaceSamples& regular,
                                             Visit&& visit) const {
  const Eigen::Vector3d x0 = nodes.col(i);
  const int Q = regular_rule_.size();
  const auto visit_at = [&](int e, const Eigen::Matrix<double, 3, 6>& X, double xi, double eta, double weight) {
    const Eigen::Matrix<double, 3, 6> N = shape_functions(xi, eta);
    const SurfacePoint p = surface_point(X, N);
    visit(e, N.row(0), p.x, p.normal, weight * p.h);
  };
  const Corners whole = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0)};
  const Eigen::Matrix<double, 6, 1> centroid_values = shape_functions(1.0 / 3.0, 1.0 / 3.0).row(0).transpose();
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const Eigen::Matrix<double, 3, 6> X = element_nodes(mesh_, nodes, e);
    const auto held = std::find_if(mesh_.node_elements[i].begin(), mesh_.node_elements[i].end(),
                                   [e](const std::pair<int, int>& p) { return p.first == e; });
    if (held != mesh_.node_elements[i].end()) {  // singular: the polar rule centred on the target
      const TriangleRule rule = element_polar_rule(X, held->second, singular_points_);
      for (int q = 0; q < rule.size(); ++q) visit_at(e, X, rule.xi[q], rule.eta[q], rule.weights[q]);
    } else if (is_far(X.col(0), X.col(1), X.col(2), X * centroid_values, x0)) {  // regular: the precomputed points
      for (int q = 0; q < Q; ++q) {
        const Eigen::Index c = static_cast<Eigen::Index>(e) * Q + q;
        visit(e, regular_values_[q], regular.x.col(c), regular.normal.col(c), regular.weight(c));
      }
    } else {  // near-singular: split until every piece is far, the regular rule on each piece
      std::vector<std::pair<Corners, int>> pieces = {{whole, 0}};
      while (!pieces.empty()) {
        const auto [piece, splits] = pieces.back();
        pieces.pop_back();
        const Eigen::Vector3d centroid = position(X, (piece[0] + piece[1] + piece[2]) / 3.0);
        if (splits < kMaxSplits &&
            !is_far(position(X, piece[0]), position(X, piece[1]), position(X, piece[2]), centroid, x0)) {
          const Eigen::Vector2d m01 = 0.5 * (piece[0] + piece[1]), m12 = 0.5 * (piece[1] + piece[2]),
                                m20 = 0.5 * (piece[2] + piece[0]);
          for (const Corners& child : {Corners{piece[0], m01, m20}, Corners{m01, piece[1], m12},
                                       Corners{m20, m12, piece[2]}, Corners{m01, m12, m20}})
            pieces.emplace_back(child, splits + 1);
          continue;
        }
        // xi = p0 + (p1 - p0) u + (p2 - p0) v: d xi d eta = |det| du dv.
        const Eigen::Vector2d e1 = piece[1] - piece[0], e2 = piece[2] - piece[0];
        const double jacobian = std::abs(e1(0) * e2(1) - e1(1) * e2(0));
        for (int q = 0; q < Q; ++q) {
          const Eigen::Vector2d xi = piece[0] + regular_rule_.xi[q] * e1 + regular_rule_.eta[q] * e2;
          visit_at(e, X, xi(0), xi(1), regular_rule_.weights[q] * jacobian);
        }
      }
    }
  }
}

Eigen::Matrix3Xd BoundaryIntegral::single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density) const {
  return single_layer(nodes, density, all_nodes());
}

Eigen::Matrix3Xd BoundaryIntegral::single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density,
                                                const std::vector<int>& targets) const {
  const int count = static_cast<int>(targets.size());
  const SurfaceSamples regular = sample_surface(mesh_, nodes, regular_rule_);
  Eigen::Matrix3Xd S(3, count);
#pragma omp parallel for schedule(dynamic, 16)
  for (int t = 0; t < count; ++t) {
    const int i = targets[t];
    const Eigen::Vector3d x0 = nodes.col(i);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for_each_source_point(i, nodes, regular,
                          [&](int e, const RowShape& N, const Eigen::Vector3d& x, const Eigen::Vector3d&, double w) {
                            Eigen::Vector3d f = Eigen::Vector3d::Zero();
                            for (int k = 0; k < 6; ++k) f += N(k) * density.col(mesh_.elements[e][k]);
                            sum += w * (stokeslet(x - x0) * f);
                          });
    S.col(t) = sum;
  }
  return S;
}

Eigen::MatrixXd BoundaryIntegral::double_layer_matrix(const Eigen::Matrix3Xd& nodes) const {
  return double_layer_matrix(nodes, all_nodes());
}

Eigen::MatrixXd BoundaryIntegral::double_layer_matrix(const Eigen::Matrix3Xd& nodes, const std::vector<int>& targets) const {
  const int n = mesh_.node_count(), count = static_cast<int>(targets.size());
  const SurfaceSamples regular = sample_surface(mesh_, nodes, regular_rule_);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * count, 3 * n);
#pragma omp parallel for schedule(dynamic, 16)
  for (int t = 0; t < count; ++t) {
    const int i = targets[t];
    const Eigen::Vector3d x0 = nodes.col(i);
    Eigen::Matrix3d total = Eigen::Matrix3d::Zero();  // int K dS, for the subtraction of u(x_i)
    for_each_source_point(i, nodes, regular,
                          [&](int e, const RowShape& N, const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double w) {
                            const Eigen::Matrix3d K = w * stresslet_dot_normal(x - x0, normal);
                            total += K;
                            for (int k = 0; k < 6; ++k) A.block<3, 3>(3 * t, 3 * mesh_.elements[e][k]) += N(k) * K;
                          });
    // int (u - u(x_i)) . K dS - 4 pi u(x_i): the rigid-motion identity, eq. (2.2).
    A.block<3, 3>(3 * t, 3 * i) -= total + 4.0 * std::numbers::pi * Eigen::Matrix3d::Identity();
  }
  return A;
}

std::vector<int> BoundaryIntegral::all_nodes() const {
  std::vector<int> all(mesh_.node_count());
  for (int i = 0; i < mesh_.node_count(); ++i) all[i] = i;
  return all;
}

Eigen::Matrix3Xd BoundaryIntegral::double_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& u) const {
  const int n = mesh_.node_count();
  const SurfaceSamples regular = sample_surface(mesh_, nodes, regular_rule_);
  Eigen::Matrix3Xd Au(3, n);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x0 = nodes.col(i);
    const Eigen::Vector3d u0 = u.col(i);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for_each_source_point(i, nodes, regular,
                          [&](int e, const RowShape& N, const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double w) {
                            Eigen::Vector3d u_x = Eigen::Vector3d::Zero();
                            for (int k = 0; k < 6; ++k) u_x += N(k) * u.col(mesh_.elements[e][k]);
                            sum += w * (stresslet_dot_normal(x - x0, normal) * (u_x - u0));
                          });
    Au.col(i) = sum - 4.0 * std::numbers::pi * u0;
  }
  return Au;
}

Eigen::Matrix3Xd BoundaryIntegral::stresslet_principal_value(const Eigen::Matrix3Xd& nodes) const {
  const int n = mesh_.node_count();
  const SurfaceSamples regular = sample_surface(mesh_, nodes, regular_rule_);
  Eigen::Matrix3Xd pv(3, 3 * n);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x0 = nodes.col(i);
    Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
    for_each_source_point(i, nodes, regular,
                          [&](int, const RowShape&, const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double w) {
                            total += w * stresslet_dot_normal(x - x0, normal);
                          });
    pv.block<3, 3>(0, 3 * i) = total;
  }
  return pv;
}

}  // namespace bendcap::threed
