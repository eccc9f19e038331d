#include "threed/boundary_integral.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/quadrature.hpp"
#include "common/stokes_green.hpp"

namespace bendcap::threed {
namespace {

// An element is near-singular for a target closer to one of its nodes than kNearFactor times its
// longest edge: the first ring around the elements holding the target. Measured on the sphere at
// level 3, factors 0.6 to 2 give the same errors to 5 %; without the treatment they are 6-10x larger.
constexpr double kNearFactor = 1.0;

// Largest angular panel of the polar rule. The angular integrand varies fastest on elements
// stretched by the mapping (the 1:2:3 ellipsoid) and in the sub-triangles of a mid-edge node,
// which span up to 117 degrees; with panels of 45 degrees, 8 points per direction agree with 32
// to 3 digits in PV int K dS there (with whole sub-triangles the 8-point error was 4x larger at level 4).
constexpr double kMaxPanelAngle = std::numbers::pi / 4.0;

// A sub-triangle (P, A, B) of the unit triangle is degenerate when P lies on the edge AB.
constexpr double kDegenerateArea = 1e-12;

using RowShape = Eigen::Matrix<double, 1, 6>;  // shape-function values at a point

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a(0) * b(1) - a(1) * b(0); }

Eigen::Vector2d local_coordinates(int k) { return {kLocalNodeCoordinates[k][0], kLocalNodeCoordinates[k][1]}; }

/// The local node of element e (node positions X) on which to centre the polar rule for the target
/// x0 whose holding elements are `holding`: the target's own local index when e holds it, the node
/// nearest to x0 when e is near-singular, -1 for the regular rule.
int polar_centre(const std::vector<std::pair<int, int>>& holding, int e, const Eigen::Matrix<double, 3, 6>& X,
                 const Eigen::Vector3d& x0) {
  for (const auto& [element, local] : holding)
    if (element == e) return local;
  int nearest = 0;
  const double distance = (X.colwise() - x0).colwise().norm().minCoeff(&nearest);
  const double size = std::max({(X.col(1) - X.col(0)).norm(), (X.col(2) - X.col(1)).norm(), (X.col(0) - X.col(2)).norm()});
  return distance < kNearFactor * size ? nearest : -1;
}

}  // namespace

BoundaryIntegral::PolarRule BoundaryIntegral::polar_rule(int local_node, int points) {
  const QuadratureRule gauss = gauss_legendre_unit(points);
  const Eigen::Vector2d P = local_coordinates(local_node);
  PolarRule rule;
  // Sub-triangles (P, A, B) over the edges AB of the unit triangle (counter-clockwise) not through P:
  // one for a vertex node, two for a mid-edge node.
  for (int edge = 0; edge < 3; ++edge) {
    const Eigen::Vector2d A = local_coordinates(edge), B = local_coordinates((edge + 1) % 3);
    const Eigen::Vector2d PA = A - P, AB = B - A;
    const double twice_area = cross2(PA, B - P);
    if (twice_area < kDegenerateArea) continue;
    // theta from the ray PA (angle 0) to the ray PB (angle alpha), in equal panels of at most
    // kMaxPanelAngle; the edge AB at rho_edge(theta).
    const double alpha = std::atan2(twice_area, PA.dot(B - P));
    const int panels = static_cast<int>(std::ceil(alpha / kMaxPanelAngle - kDegenerateArea));
    const double panel_angle = alpha / panels;
    const Eigen::Vector2d e0 = PA.normalized();
    const Eigen::Vector2d e1(-e0(1), e0(0));
    for (int panel = 0; panel < panels; ++panel)
      for (int j = 0; j < points; ++j) {
        const double theta = panel_angle * (panel + gauss.nodes[j]);
        const Eigen::Vector2d direction = std::cos(theta) * e0 + std::sin(theta) * e1;
        // P + rho_edge direction = A + s AB  =>  rho_edge = (PA x AB) / (direction x AB).
        const double rho_edge = cross2(PA, AB) / cross2(direction, AB);
        for (int m = 0; m < points; ++m) {
          const double rho = rho_edge * gauss.nodes[m];
          const Eigen::Vector2d point = P + rho * direction;
          // d xi d eta = rho d rho d theta, with d rho = rho_edge dt and d theta = panel_angle dv.
          rule.weight.push_back(panel_angle * gauss.weights[j] * rho_edge * gauss.weights[m] * rho);
          rule.shape.push_back(shape_functions(point(0), point(1)));
        }
      }
  }
  return rule;
}

BoundaryIntegral::BoundaryIntegral(const TriangleMesh& mesh, int regular_order, int singular_points)
    : mesh_(mesh), regular_rule_(triangle_rule(regular_order)) {
  if (singular_points < 1)
    throw std::invalid_argument("BoundaryIntegral: singular_points must be >= 1 (got " +
                                std::to_string(singular_points) + ")");
  for (int q = 0; q < regular_rule_.size(); ++q)
    regular_values_.push_back(shape_functions(regular_rule_.xi[q], regular_rule_.eta[q]).row(0));
  for (int k = 0; k < 6; ++k) polar_[k] = polar_rule(k, singular_points);
}

template <class Visit>
void BoundaryIntegral::for_each_source_point(int i, const Eigen::Matrix3Xd& nodes, const SurfaceSamples& regular,
                                             Visit&& visit) const {
  const Eigen::Vector3d x0 = nodes.col(i);
  const int Q = regular_rule_.size();
  for (int e = 0; e < mesh_.element_count(); ++e) {
    const Eigen::Matrix<double, 3, 6> X = element_nodes(mesh_, nodes, e);
    const int centre = polar_centre(mesh_.node_elements[i], e, X, x0);
    if (centre < 0) {
      for (int q = 0; q < Q; ++q) {
        const Eigen::Index c = static_cast<Eigen::Index>(e) * Q + q;
        visit(e, regular_values_[q], regular.x.col(c), regular.normal.col(c), regular.weight(c));
      }
      continue;
    }
    const PolarRule& rule = polar_[centre];
    for (std::size_t q = 0; q < rule.weight.size(); ++q) {
      const Eigen::Matrix<double, 3, 6>& N = rule.shape[q];
      const Eigen::Vector3d x = X * N.row(0).transpose();
      const Eigen::Vector3d area_normal = (X * N.row(1).transpose()).cross(X * N.row(2).transpose());
      const double h = area_normal.norm();
      visit(e, N.row(0), x, Eigen::Vector3d(area_normal / h), rule.weight[q] * h);
    }
  }
}

Eigen::Matrix3Xd BoundaryIntegral::single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density) const {
  const int n = mesh_.node_count();
  const SurfaceSamples regular = sample_surface(mesh_, nodes, regular_rule_);
  Eigen::Matrix3Xd S(3, n);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x0 = nodes.col(i);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for_each_source_point(i, nodes, regular,
                          [&](int e, const RowShape& N, const Eigen::Vector3d& x, const Eigen::Vector3d&, double w) {
                            Eigen::Vector3d f = Eigen::Vector3d::Zero();
                            for (int k = 0; k < 6; ++k) f += N(k) * density.col(mesh_.elements[e][k]);
                            sum += w * (stokeslet(x - x0) * f);
                          });
    S.col(i) = sum;
  }
  return S;
}

Eigen::MatrixXd BoundaryIntegral::double_layer_matrix(const Eigen::Matrix3Xd& nodes) const {
  const int n = mesh_.node_count();
  const SurfaceSamples regular = sample_surface(mesh_, nodes, regular_rule_);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * n, 3 * n);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x0 = nodes.col(i);
    Eigen::Matrix3d total = Eigen::Matrix3d::Zero();  // int K dS, for the subtraction of u(x_i)
    for_each_source_point(i, nodes, regular, [&](int e, const RowShape& N, const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double w) {
      const Eigen::Matrix3d K = w * stresslet_dot_normal(x - x0, normal);
      total += K;
      for (int k = 0; k < 6; ++k) A.block<3, 3>(3 * i, 3 * mesh_.elements[e][k]) += N(k) * K;
    });
    // int (u - u(x_i)) . K dS - 4 pi u(x_i): the rigid-motion identity, eq. (2.2).
    A.block<3, 3>(3 * i, 3 * i) -= total + 4.0 * std::numbers::pi * Eigen::Matrix3d::Identity();
  }
  return A;
}

Eigen::Matrix3Xd BoundaryIntegral::double_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& u) const {
  // The rows of double_layer_matrix applied to u without storing them (same points, same sums).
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
    for_each_source_point(i, nodes, regular, [&](int, const RowShape&, const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double w) {
      total += w * stresslet_dot_normal(x - x0, normal);
    });
    pv.block<3, 3>(0, 3 * i) = total;
  }
  return pv;
}

}  // namespace bendcap::threed
