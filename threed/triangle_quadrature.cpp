#include "threed/triangle_quadrature.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace bendcap::threed {
namespace {

constexpr int kRadonDegree = 5;

// Largest angular panel of the polar rule: with 8 points per direction and panels of 45 degrees,
// PV int K dS over the elements of the 1:2:3 ellipsoid holding a node agrees with 40 points to
// 1e-7 relative (1e-5 with 90-degree panels, 7e-5 with whole sub-triangles).
constexpr double kMaxPanelAngle = std::numbers::pi / 4.0;
// A sub-triangle (centre, A, B) is empty when the centre lies on the edge AB (twice its area).
constexpr double kEmptySubTriangle = 1e-12;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a(0) * b(1) - a(1) * b(0); }

void add_point(TriangleRule& rule, double xi, double eta, double weight) {
  rule.xi.push_back(xi);
  rule.eta.push_back(eta);
  rule.weights.push_back(weight);
}

/// The three points of the orbit (a, a), (1 - 2a, a), (a, 1 - 2a), each with the given weight.
void add_orbit(TriangleRule& rule, double a, double weight) {
  add_point(rule, a, a, weight);
  add_point(rule, 1.0 - 2.0 * a, a, weight);
  add_point(rule, a, 1.0 - 2.0 * a, weight);
}

TriangleRule centroid_rule() {
  TriangleRule rule;
  rule.degree = 1;
  add_point(rule, 1.0 / 3.0, 1.0 / 3.0, 0.5);
  return rule;
}

TriangleRule three_point_rule() {
  TriangleRule rule;
  rule.degree = 2;
  add_orbit(rule, 1.0 / 6.0, 1.0 / 6.0);
  return rule;
}

/// Radon (1948): the centroid and two three-point orbits, degree 5. Weights relative to the
/// area: 9/40 and (155 -+ sqrt 15)/1200 at a = (6 -+ sqrt 15)/21.
TriangleRule radon_rule() {
  const double s15 = std::sqrt(15.0);
  TriangleRule rule;
  rule.degree = kRadonDegree;
  add_point(rule, 1.0 / 3.0, 1.0 / 3.0, 0.5 * 9.0 / 40.0);
  add_orbit(rule, (6.0 - s15) / 21.0, 0.5 * (155.0 - s15) / 1200.0);
  add_orbit(rule, (6.0 + s15) / 21.0, 0.5 * (155.0 + s15) / 1200.0);
  return rule;
}

}  // namespace

TriangleRule collapsed_gauss_rule(int n) {
  if (n < 1) throw std::invalid_argument("collapsed_gauss_rule: n must be >= 1 (got " + std::to_string(n) + ")");
  const QuadratureRule gauss = gauss_legendre_unit(n);
  TriangleRule rule;
  // xi^p eta^q becomes u^p (1 - u)^(q + 1) v^q: degree p + q + 1 <= 2n - 1 in u.
  rule.degree = 2 * n - 2;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = gauss.nodes[i], v = gauss.nodes[j];
      add_point(rule, u, (1.0 - u) * v, gauss.weights[i] * gauss.weights[j] * (1.0 - u));
    }
  return rule;
}

TriangleRule triangle_rule(int order) {
  if (order < 0) throw std::invalid_argument("triangle rule order must be >= 0 (got " + std::to_string(order) + ")");
  if (order <= 1) return centroid_rule();
  if (order == 2) return three_point_rule();
  if (order <= kRadonDegree) return radon_rule();
  return collapsed_gauss_rule((order + 3) / 2);
}

TriangleRule padded_rule(const TriangleRule& rule, int width) {
  if (width < 1 || rule.size() < 1)
    throw std::invalid_argument("padded_rule: needs a rule with points and width >= 1 (got width " +
                                std::to_string(width) + ", " + std::to_string(rule.size()) + " points)");
  TriangleRule padded = rule;
  while (padded.size() % width != 0) add_point(padded, rule.xi[0], rule.eta[0], 0.0);
  return padded;
}

TriangleRule polar_triangle_rule(const Eigen::Vector2d& centre, const Eigen::Matrix2d& metric_factor, int n) {
  if (n < 1) throw std::invalid_argument("polar_triangle_rule: n must be >= 1 (got " + std::to_string(n) + ")");
  TriangleRule rule;
  append_polar_triangle_rule(centre, metric_factor, gauss_legendre_unit(n), rule);
  return rule;
}

void append_polar_triangle_rule(const Eigen::Vector2d& centre, const Eigen::Matrix2d& metric_factor,
                                const QuadratureRule& gauss, TriangleRule& rule) {
  const Eigen::Matrix2d& L = metric_factor;
  const double det_L = L.determinant();
  // det L > 0 keeps the mapped sub-triangles counter-clockwise (the Cholesky factor has it).
  if (!(det_L > 0.0))
    throw std::invalid_argument("polar_triangle_rule: the metric factor must have det > 0 (got " +
                                std::to_string(det_L) + ")");
  const Eigen::Matrix2d L_inverse = L.inverse();
  const std::array<Eigen::Vector2d, 3> vertices = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0),
                                                   Eigen::Vector2d(0.0, 1.0)};
  const int n = static_cast<int>(gauss.nodes.size());
  for (int edge = 0; edge < 3; ++edge) {
    const Eigen::Vector2d& A = vertices[edge];
    const Eigen::Vector2d& B = vertices[(edge + 1) % 3];
    if (cross2(A - centre, B - centre) < kEmptySubTriangle) continue;
    // The sub-triangle in the mapped plane y = L (xi - centre): apex 0, rays to a and b.
    const Eigen::Vector2d a = L * (A - centre), b = L * (B - centre), ab = b - a;
    const double alpha = std::atan2(cross2(a, b), a.dot(b));  // angle at the apex, in (0, pi)
    const int panels = static_cast<int>(std::ceil(alpha / kMaxPanelAngle));
    const double panel_angle = alpha / panels;
    const Eigen::Vector2d e0 = a.normalized();
    const Eigen::Vector2d e1(-e0(1), e0(0));
    for (int panel = 0; panel < panels; ++panel)
      for (int j = 0; j < n; ++j) {
        const double psi = panel_angle * (panel + gauss.nodes[j]);
        const Eigen::Vector2d direction = std::cos(psi) * e0 + std::sin(psi) * e1;
        // rho_edge direction = a + s ab  =>  rho_edge = (a x ab) / (direction x ab).
        const double rho_edge = cross2(a, ab) / cross2(direction, ab);
        for (int m = 0; m < n; ++m) {
          const double rho = rho_edge * gauss.nodes[m];
          const Eigen::Vector2d point = centre + L_inverse * (rho * direction);
          // d xi d eta = rho d rho d psi / det L, with d rho = rho_edge dt and d psi = panel_angle dv.
          add_point(rule, point(0), point(1),
                    panel_angle * gauss.weights[j] * rho_edge * gauss.weights[m] * rho / det_L);
        }
      }
  }
}

}  // namespace bendcap::threed
