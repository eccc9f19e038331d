// Tests of threed/plane_trace: the z = 0 trace of a curved six-node mesh and its deformation
// measures A, B, D_xy, theta_xy (section 6 of [Pozrikidis2001]), on ellipsoid meshes mapped from
// unit_sphere_mesh (threed/mesh.hpp), whose z = 0 section is a known ellipse.

#include "common/tests/scratch_files.hpp"
#include "threed/plane_trace.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "threed/mesh.hpp"

namespace bendcap::threed {
namespace {

namespace fs = std::filesystem;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

/// Rotation by `degrees` about the unit axis `axis`.
Matrix3d rotation(double degrees, const Vector3d& axis) {
  return Eigen::AngleAxisd(degrees * kPi / 180.0, axis.normalized()).toRotationMatrix();
}

/// The ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1: the unit-sphere mesh turned by `pre` (so that
/// elements cross the plane at arbitrary places; nodes stay on the sphere), scaled by (a, b, c),
/// rotated by `theta_deg` about z and shifted by dz along z. Every node lies on the ellipsoid.
TriangleMesh ellipsoid_mesh(int level, double a, double b, double c, double theta_deg,
                            const Matrix3d& pre = Matrix3d::Identity(), double dz = 0.0) {
  TriangleMesh mesh = unit_sphere_mesh(level);
  const Matrix3d map = rotation(theta_deg, Vector3d::UnitZ()) * Vector3d(a, b, c).asDiagonal() * pre;
  mesh.nodes = map * mesh.nodes;
  mesh.nodes.row(2).array() += dz;
  return mesh;
}

/// The distance of p from the ellipse of semi-axes (a, b) inclined by theta_deg, to first order:
/// (F(p) - 1) / |grad F| with F = u^2/a^2 + v^2/b^2 in the ellipse's axes (u, v).
double ellipse_distance(const Vector2d& p, double a, double b, double theta_deg) {
  const double t = theta_deg * kPi / 180.0;
  const double u = std::cos(t) * p.x() + std::sin(t) * p.y();
  const double v = -std::sin(t) * p.x() + std::cos(t) * p.y();
  const double f = u * u / (a * a) + v * v / (b * b) - 1.0;
  return f / std::hypot(2.0 * u / (a * a), 2.0 * v / (b * b));
}

/// Twice the signed area of a closed polygon, summed over the fan of triangles from its first
/// point (not the edge-by-edge shoelace sum that plane_trace.cpp uses, so the check is independent).
double twice_signed_area(const std::vector<Vector2d>& poly) {
  double s = 0.0;
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    const Vector2d u = poly[i] - poly.front();
    const Vector2d v = poly[i + 1] - poly.front();
    s += u.x() * v.y() - u.y() * v.x();
  }
  return s;
}

/// Whether the polar angle about `c` increases strictly from each point to the next, going once
/// around (counterclockwise and star-shaped about c).
bool polar_angle_increases(const std::vector<Vector2d>& poly, const Vector2d& c) {
  double total = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector2d p = poly[i] - c;
    const Vector2d q = poly[(i + 1) % poly.size()] - c;
    const double dphi = std::atan2(p.x() * q.y() - p.y() * q.x(), p.dot(q));
    if (!(dphi > 0.0)) return false;
    total += dphi;
  }
  return std::abs(total - 2.0 * kPi) < 1e-9;
}

/// The analytic ellipse (semi-axes a, b, inclined by theta_deg) sampled at n polar parameter
/// values starting at t0 (counterclockwise).
std::vector<Vector2d> sampled_ellipse(double a, double b, double theta_deg, int n, double t0) {
  const double t = theta_deg * kPi / 180.0;
  std::vector<Vector2d> out;
  for (int i = 0; i < n; ++i) {
    const double s = t0 + 2.0 * kPi * i / n;
    const Vector2d local(a * std::cos(s), b * std::sin(s));
    out.emplace_back(std::cos(t) * local.x() - std::sin(t) * local.y(),
                     std::sin(t) * local.x() + std::cos(t) * local.y());
  }
  return out;
}


/// An arbitrary rotation of the sphere mesh, so that elements cross z = 0 at generic places.
Matrix3d generic_turn() { return rotation(37.0, Vector3d(1.0, 2.0, 3.0)); }

/// Least-squares slope of y against x.
double fitted_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// Whether the closed polygon has no two non-adjacent edges that intersect.
bool is_simple(const std::vector<Vector2d>& poly) {
  auto orient = [](const Vector2d& a, const Vector2d& b, const Vector2d& c) {
    const double s = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return (s > 0.0) - (s < 0.0);
  };
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      const Vector2d& a = poly[i];
      const Vector2d& b = poly[(i + 1) % n];
      const Vector2d& c = poly[j];
      const Vector2d& d = poly[(j + 1) % n];
      if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0) return false;
    }
  }
  return true;
}

constexpr double kA = 1.5;
constexpr double kB = 0.8;
constexpr double kTheta = 30.0;
const double kD = (kA - kB) / (kA + kB);

struct TraceErrors {
  double max_distance;  // largest distance of a trace point from the exact ellipse
  double A, B, D, theta_deg;
};

TraceErrors trace_errors(const std::vector<Vector2d>& trace, double a, double b, double theta_deg) {
  TraceErrors err{};
  for (const Vector2d& p : trace) {
    err.max_distance = std::max(err.max_distance, std::abs(ellipse_distance(p, a, b, theta_deg)));
  }
  const TraceMeasures m = trace_measures(trace);
  err.A = std::abs(m.A - a);
  err.B = std::abs(m.B - b);
  err.D = std::abs(m.D_xy - (a - b) / (a + b));
  err.theta_deg = std::abs(m.theta_xy - theta_deg);
  return err;
}

void print(const char* label, const TraceErrors& e, std::size_t points) {
  std::printf("  %-34s points %5zu  |dist| %.2e  A %.2e  B %.2e  D %.2e  theta %.2e deg\n", label, points,
              e.max_distance, e.A, e.B, e.D, e.theta_deg);
}

// Tolerances for the level-3 (512-element) meshes with the default 8 x 8 sub-triangles: the
// largest errors measured over the generic cases below (point distance 8.3e-5, A or B 4.5e-5,
// D_xy 1.8e-5, theta_xy 0.046 degrees), times about 3. They are the geometric error of the
// quadratic elements, not of the trace (see SubdivisionBarelyMattersForAB).
constexpr double kDistanceTol3 = 3e-4;
constexpr double kAxisTol3 = 1.5e-4;
constexpr double kDTol3 = 6e-5;
constexpr double kThetaTolDeg3 = 0.15;

void expect_level3_accuracy(const TraceErrors& e) {
  EXPECT_LT(e.max_distance, kDistanceTol3);
  EXPECT_LT(e.A, kAxisTol3);
  EXPECT_LT(e.B, kAxisTol3);
  EXPECT_LT(e.D, kDTol3);
  EXPECT_LT(e.theta_deg, kThetaTolDeg3);
}

// The octahedron's equator lies along element edges: every equatorial node has z = 0 exactly
// and the trace runs through nodes, the degenerate case of the chaining (zero-length segments
// merged). A and B are attained at the octahedron's vertices, which lie on the ellipsoid.
TEST(Z0Trace, EllipsoidThroughNodesGivesTheInclinedEllipse) {
  const std::vector<Vector2d> trace = z0_trace(ellipsoid_mesh(3, kA, kB, 1.1, kTheta));
  EXPECT_EQ(trace.size(), 32u * 8u);  // 32 element edges on the equator, 8 sub-edges each
  EXPECT_GT(twice_signed_area(trace), 0.0);
  EXPECT_TRUE(polar_angle_increases(trace, trace_centroid(trace)));
  const TraceErrors e = trace_errors(trace, kA, kB, kTheta);
  print("through nodes, level 3", e, trace.size());
  constexpr double kDistanceTol = 2e-5;  // measured 4.3e-6: only the element edges' error
  constexpr double kNodeExactTol = 1e-12;  // A and B at nodes on the ellipsoid: round-off
  EXPECT_LT(e.max_distance, kDistanceTol);
  EXPECT_LT(e.A, kNodeExactTol);
  EXPECT_LT(e.B, kNodeExactTol);
  EXPECT_LT(e.D, kNodeExactTol);
  EXPECT_LT(e.theta_deg, 1e-9);
  constexpr double kSymmetricCentroidTol = 1e-12;  // the mesh is centrally symmetric
  EXPECT_LT(trace_centroid(trace).norm(), kSymmetricCentroidTol);
}

// The sphere mesh turned by an arbitrary rotation first: the plane cuts through elements at
// generic places, and the trace points are roots on the curved elements.
TEST(Z0Trace, EllipsoidCutThroughElementsGivesTheInclinedEllipse) {
  const std::vector<Vector2d> trace = z0_trace(ellipsoid_mesh(3, kA, kB, 1.1, kTheta, generic_turn()));
  EXPECT_GT(trace.size(), 400u);  // about 60 elements crossed, 8 sub-edges each
  EXPECT_GT(twice_signed_area(trace), 0.0);
  EXPECT_TRUE(polar_angle_increases(trace, trace_centroid(trace)));
  const TraceErrors e = trace_errors(trace, kA, kB, kTheta);
  print("generic cut, level 3", e, trace.size());
  expect_level3_accuracy(e);
  // The polygon's chords (length h) miss about (1/12) kappa h^3 each: relative deficit of
  // order h^2, measured 1.05e-4.
  constexpr double kAreaRelTol = 4e-4;
  EXPECT_NEAR(0.5 * twice_signed_area(trace) / (kPi * kA * kB), 1.0, kAreaRelTol);
}

// A capsule off the plane's centre: z = 0 cuts the ellipsoid centred at z = -dz in the ellipse
// of semi-axes scaled by sqrt(1 - dz^2/c^2).
TEST(Z0Trace, ShiftedEllipsoidGivesTheScaledSection) {
  constexpr double c = 1.1;
  constexpr double dz = 0.35;
  const double s = std::sqrt(1.0 - dz * dz / (c * c));
  const std::vector<Vector2d> trace = z0_trace(ellipsoid_mesh(3, kA, kB, c, kTheta, generic_turn(), dz));
  EXPECT_GT(twice_signed_area(trace), 0.0);
  const TraceErrors e = trace_errors(trace, s * kA, s * kB, kTheta);
  print("shifted by dz = 0.35, level 3", e, trace.size());
  expect_level3_accuracy(e);
}

// A flattened capsule (semi-axes 1.5, 0.8, 0.3) tilted by 50 degrees about its long axis, then
// inclined by 30 degrees about z: the plane cuts steep, strongly curved elements obliquely. The
// section of x = M u (|u| = 1) by z = 0 is x^T Q x = 1 with Q the (x, y) block of (M M^T)^-1;
// the tilt about the long (x) axis keeps it symmetric about that axis, so theta_xy = 30.
TEST(Z0Trace, FlattenedTiltedEllipsoidGivesTheSectionEllipse) {
  const Matrix3d tilt = rotation(50.0, Vector3d::UnitX()) * Vector3d(kA, kB, 0.3).asDiagonal();
  TriangleMesh mesh = unit_sphere_mesh(3);
  mesh.nodes = rotation(kTheta, Vector3d::UnitZ()) * tilt * generic_turn() * mesh.nodes;
  const Eigen::Matrix2d q = (tilt * tilt.transpose()).inverse().topLeftCorner<2, 2>();
  // The section in the ellipse's own axes: q is diagonal (symmetric about the x-axis).
  ASSERT_LT(std::abs(q(0, 1)), 1e-12);
  const double a = 1.0 / std::sqrt(q(0, 0));
  const double b = 1.0 / std::sqrt(q(1, 1));
  const std::vector<Vector2d> trace = z0_trace(mesh);
  EXPECT_GT(twice_signed_area(trace), 0.0);
  const TraceErrors e = trace_errors(trace, a, b, kTheta);
  std::printf("  section semi-axes a = %.6f, b = %.6f\n", a, b);
  print("flattened and tilted, level 3", e, trace.size());
  // Measured: distance 7.8e-5, A 8.2e-6, B 5.3e-6, D 2.8e-6, theta 0.002 degrees.
  expect_level3_accuracy(e);
}

// The error falls with the mesh level as the geometric error of quadratic elements, O(h^3):
// the least-squares order of the largest point distance over levels 2, 3, 4 (measured 3.7).
TEST(Z0Trace, ErrorFallsWithMeshLevelAtThirdOrder) {
  std::vector<double> log_h, log_distance, log_d;
  for (int level = 2; level <= 4; ++level) {
    const std::vector<Vector2d> trace = z0_trace(ellipsoid_mesh(level, kA, kB, 1.1, kTheta, generic_turn()));
    const TraceErrors e = trace_errors(trace, kA, kB, kTheta);
    print(("generic cut, level " + std::to_string(level)).c_str(), e, trace.size());
    log_h.push_back(-level * std::log(2.0));
    log_distance.push_back(std::log(e.max_distance));
    log_d.push_back(std::log(e.D));
  }
  const double order = fitted_slope(log_h, log_distance);
  std::printf("  fitted order: distance %.2f, D_xy %.2f\n", order, fitted_slope(log_h, log_d));
  constexpr double kMinOrder = 3.0;  // cubic geometric error, measured 3.7
  EXPECT_GT(order, kMinOrder);
  EXPECT_GT(fitted_slope(log_h, log_d), kMinOrder);  // measured 5.9
}

// The points lie on the curved elements' section whatever the subdivision, so A, B and D_xy
// barely depend on it (with the parabola refinement); only the point count does.
TEST(Z0Trace, SubdivisionBarelyMattersForAB) {
  const TriangleMesh mesh = ellipsoid_mesh(3, kA, kB, 1.1, kTheta, generic_turn());
  std::size_t previous = 0;
  for (const int n : {1, 2, 4, 8, 16}) {
    const std::vector<Vector2d> trace = z0_trace(mesh, n);
    const TraceErrors e = trace_errors(trace, kA, kB, kTheta);
    print(("generic cut, level 3, subdivisions " + std::to_string(n)).c_str(), e, trace.size());
    expect_level3_accuracy(e);
    if (previous > 0) {
      EXPECT_GT(trace.size() + 10, 2 * previous);  // about proportional to n
    }
    previous = trace.size();
  }
}

// Connectivity, not polar angle, orders the points: a crescent-shaped section (not star-shaped
// about its centroid) comes out as one simple counterclockwise polygon. The map
// (x, y, z) -> (1.5 x, 0.4 y + 0.8 x^2, z) of the unit sphere has Jacobian 0.6 in the plane, so
// the section's area is 0.6 pi.
TEST(Z0Trace, CrescentSectionIsChainedByConnectivity) {
  TriangleMesh mesh = unit_sphere_mesh(3);
  mesh.nodes = generic_turn() * mesh.nodes;
  for (Eigen::Index i = 0; i < mesh.nodes.cols(); ++i) {
    const Vector3d p = mesh.nodes.col(i);
    mesh.nodes.col(i) = Vector3d(1.5 * p.x(), 0.4 * p.y() + 0.8 * p.x() * p.x(), p.z());
  }
  const std::vector<Vector2d> trace = z0_trace(mesh);
  EXPECT_FALSE(polar_angle_increases(trace, trace_centroid(trace)));
  EXPECT_TRUE(is_simple(trace));
  std::printf("  crescent: %zu points, area / (0.6 pi) - 1 = %.2e\n", trace.size(),
              0.5 * twice_signed_area(trace) / (0.6 * kPi) - 1.0);
  constexpr double kAreaRelTol = 4e-4;  // chords, as for the ellipse: measured 1.05e-4
  EXPECT_NEAR(0.5 * twice_signed_area(trace) / (0.6 * kPi), 1.0, kAreaRelTol);
}

// Elements oriented inward give the segments backwards; the trace is still counterclockwise,
// and the same set of points.
TEST(Z0Trace, InwardOrientedMeshStillGivesCounterclockwise) {
  const TriangleMesh mesh = ellipsoid_mesh(2, kA, kB, 1.1, kTheta, generic_turn());
  TriangleMesh flipped = mesh;
  for (std::array<int, 6>& el : flipped.elements) el = {el[0], el[2], el[1], el[5], el[4], el[3]};
  const std::vector<Vector2d> out = z0_trace(mesh);
  const std::vector<Vector2d> in = z0_trace(flipped);
  ASSERT_EQ(in.size(), out.size());
  EXPECT_GT(twice_signed_area(in), 0.0);
  const TraceMeasures m_out = trace_measures(out);
  const TraceMeasures m_in = trace_measures(in);
  constexpr double kSameTol = 1e-12;  // the same points, maybe another starting point
  EXPECT_NEAR(m_in.A, m_out.A, kSameTol);
  EXPECT_NEAR(m_in.B, m_out.B, kSameTol);
  EXPECT_NEAR(m_in.theta_xy, m_out.theta_xy, 1e-9);
}

// The overload with separate node positions is the mesh with its nodes replaced.
TEST(Z0Trace, DeformedNodesOverloadMatchesReplacedNodes) {
  const TriangleMesh mesh = unit_sphere_mesh(2);
  const TriangleMesh ellipsoid = ellipsoid_mesh(2, kA, kB, 1.1, kTheta, generic_turn());
  const std::vector<Vector2d> a = z0_trace(mesh, ellipsoid.nodes);
  const std::vector<Vector2d> b = z0_trace(ellipsoid);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_THROW(z0_trace(mesh, Eigen::Matrix3Xd::Zero(3, 5)), std::invalid_argument);
}

TEST(Z0Trace, MeshAwayFromThePlaneGivesAnEmptyTrace) {
  TriangleMesh mesh = unit_sphere_mesh(2);
  mesh.nodes.row(2).array() += 1.5;
  EXPECT_TRUE(z0_trace(mesh).empty());
}

// A single six-node element crossing z = 0 is an open surface: its trace is not closed.
TEST(Z0Trace, OpenSurfaceOrBadSubdivisionThrows) {
  TriangleMesh element;
  element.nodes.resize(3, 6);
  element.nodes << 0.0, 1.0, 0.0, 0.5, 0.5, 0.0,  //
      0.0, 0.0, 1.0, 0.0, 0.5, 0.5,                 //
      -0.5, 0.5, 0.5, 0.0, 0.5, 0.0;
  element.elements = {{0, 1, 2, 3, 4, 5}};
  EXPECT_THROW(z0_trace(element), std::invalid_argument);
  EXPECT_THROW(z0_trace(unit_sphere_mesh(1), 0), std::invalid_argument);
}

// Sampled analytic ellipses: the discrete extremum is O(h^2) off, the parabola through the
// extremal point and its neighbours O(h^4) (measured 1.1e-5 and 7.0e-7 for A at n = 64, 128,
// discrete 7.1e-4 and 1.8e-4).
TEST(TraceMeasures, ParabolaRefinementIsFourthOrder) {
  std::vector<double> log_h, log_a, log_b;
  for (const int n : {32, 64, 128}) {
    // Started off the axes, so that no sample falls on an extremum.
    const std::vector<Vector2d> trace = sampled_ellipse(kA, kB, kTheta, n, 0.37 * 2.0 * kPi / n);
    double r_max = 0.0;
    for (const Vector2d& p : trace) r_max = std::max(r_max, p.norm());
    const TraceMeasures m = trace_measures(trace);
    std::printf("  n %4d  discrete A error %.2e  refined A %.2e  B %.2e  D %.2e  theta %.2e deg\n", n,
                kA - r_max, std::abs(m.A - kA), std::abs(m.B - kB), std::abs(m.D_xy - kD),
                std::abs(m.theta_xy - kTheta));
    EXPECT_LT(std::abs(m.A - kA), 0.1 * (kA - r_max));
    log_h.push_back(std::log(1.0 / n));
    log_a.push_back(std::log(std::abs(m.A - kA)));
    log_b.push_back(std::log(std::abs(m.B - kB)));
  }
  constexpr double kMinOrder = 3.5;  // measured 4.0 for both
  EXPECT_GT(fitted_slope(log_h, log_a), kMinOrder);
  EXPECT_GT(fitted_slope(log_h, log_b), kMinOrder);
}

// theta_xy is the long axis' inclination modulo 180 degrees, in (-90, 90].
TEST(TraceMeasures, ThetaIsReducedIntoMinus90To90) {
  constexpr double kThetaTol = 1e-6;  // the samples fall on the axes: round-off only
  for (const auto& [inclination, expected] :
       std::vector<std::pair<double, double>>{{0.0, 0.0}, {30.0, 30.0}, {90.0, 90.0}, {120.0, -60.0},
                                              {180.0, 0.0}, {-90.0, 90.0}, {-45.0, -45.0}, {250.0, 70.0}}) {
    const TraceMeasures m = trace_measures(sampled_ellipse(kA, kB, inclination, 360, 0.0));
    EXPECT_NEAR(m.theta_xy, expected, kThetaTol) << "inclination " << inclination;
    EXPECT_NEAR(m.D_xy, kD, 1e-12);
  }
  EXPECT_THROW(trace_measures({Vector2d(0, 0), Vector2d(1, 0)}), std::invalid_argument);
}

// The centroid is the area centroid, not the mean of unevenly spaced points.
TEST(TraceMeasures, CentroidIsTheAreaCentroid) {
  // A unit square with extra points crowded on one side.
  const std::vector<Vector2d> square = {{0, 0}, {1, 0}, {1, 0.25}, {1, 0.5}, {1, 0.75}, {1, 1}, {0, 1}};
  EXPECT_LT((trace_centroid(square) - Vector2d(0.5, 0.5)).norm(), 1e-15);
}

TEST(TraceCsv, WritesXYColumnsThatReadBack) {
  const fs::path dir = testing_support::scratch_dir("plane_trace_test");
  const std::vector<Vector2d> trace = sampled_ellipse(kA, kB, kTheta, 7, 0.1);
  write_trace_csv(dir / "trace_z0.csv", trace);
  std::ifstream in(dir / "trace_z0.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string x, y;
    std::getline(cells, x, ',');
    std::getline(cells, y, ',');
    ASSERT_LT(rows, trace.size());
    EXPECT_EQ(std::stod(x), trace[rows].x());
    EXPECT_EQ(std::stod(y), trace[rows].y());
    ++rows;
  }
  EXPECT_EQ(rows, trace.size());
}

}  // namespace
}  // namespace bendcap::threed
