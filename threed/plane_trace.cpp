#include "threed/plane_trace.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "common/output.hpp"

namespace bendcap::threed {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

/// Position on a six-node element (node positions x) at local coordinates (xi, eta): the shape
/// functions of mesh.hpp.
Vector3d element_point(const ElementNodes& x, double xi, double eta) {
  return x * shape_functions(xi, eta).row(0).transpose();
}

/// Identifies a sub-grid node across elements, so that the elements sharing an edge agree on
/// its position and side of the plane: kind 0 = mesh vertex (a = node index); kind 1 = interior
/// point of the element edge from vertex a to vertex b (a < b), k steps of 1/n from a; kind 2 =
/// interior of element a at grid point (b, k).
struct SubNodeKey {
  int kind;
  int a;
  int b;
  int k;
  bool operator==(const SubNodeKey&) const = default;
};

struct SubNodeKeyHash {
  std::size_t operator()(const SubNodeKey& key) const {
    std::uint64_t h = static_cast<std::uint64_t>(key.kind);
    for (const int v : {key.a, key.b, key.k}) h = h * 0x100000001b3ULL ^ static_cast<std::uint32_t>(v);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// Where the curve through xa, xm, xb (t = 0, 1/2, 1 of a quadratic, on opposite sides of z = 0
/// at its ends) crosses z = 0: an end on the plane exactly (so that the point merges with the
/// other elements' points there), else the root of z(t) by TOMS 748 (Boost.Math).
Vector3d plane_crossing(const Vector3d& xa, const Vector3d& xm, const Vector3d& xb) {
  if (xa.z() == 0.0) return xa;
  if (xb.z() == 0.0) return xb;
  // Quadratic Lagrange interpolation through t = 0, 1/2, 1.
  const auto along = [&](double t) -> Vector3d {
    return (1.0 - t) * (1.0 - 2.0 * t) * xa + 4.0 * t * (1.0 - t) * xm + t * (2.0 * t - 1.0) * xb;
  };
  // z(0) = xa.z() and z(1) = xb.z() have opposite signs (neither is 0 here): a bracket.
  std::uintmax_t iterations = 100;
  const auto [lo, hi] = boost::math::tools::toms748_solve([&](double t) { return along(t).z(); }, 0.0, 1.0, xa.z(),
                                                          xb.z(), boost::math::tools::eps_tolerance<double>(), iterations);
  return along(0.5 * (lo + hi));
}

/// The nodes of the elements' n x n sub-grids, one index and one position per node of the
/// subdivided mesh: a sub-grid node on an edge or at a vertex is shared by the elements that meet
/// there, so that they see the same node values.
class SubGridNodes {
 public:
  using GridPoint = std::array<int, 2>;  ///< (i, j): the sub-grid point (xi, eta) = (i, j) / n

  SubGridNodes(const TriangleMesh& mesh, int n) : mesh_(mesh), n_(n) {}

  /// Makes element e, whose node positions are x, the current one.
  void set_element(int e, const ElementNodes& x) {
    e_ = e;
    x_ = &x;
    ids_.assign(static_cast<std::size_t>((n_ + 1) * (n_ + 2) / 2), -1);
  }

  /// The global index of a sub-grid node of the current element, its position computed on
  /// first use (by whichever element reaches it first).
  int id(GridPoint p) {
    const auto [i, j] = p;
    const std::size_t local = static_cast<std::size_t>(j * (n_ + 1) - j * (j - 1) / 2 + i);
    if (ids_[local] >= 0) return ids_[local];
    const auto [it, inserted] = node_ids_.try_emplace(key_of(p), static_cast<int>(positions_.size()));
    if (inserted) {
      positions_.push_back(element_point(*x_, static_cast<double>(i) / n_, static_cast<double>(j) / n_));
    }
    ids_[local] = it->second;
    return it->second;
  }

  const Vector3d& position(int id) const { return positions_[static_cast<std::size_t>(id)]; }

 private:
  SubNodeKey key_of(GridPoint p) const {
    const std::array<int, 6>& element = mesh_.elements[static_cast<std::size_t>(e_)];
    const int n = n_;
    const auto [i, j] = p;
    if (i == 0 && j == 0) return {0, element[0], 0, 0};
    if (i == n && j == 0) return {0, element[1], 0, 0};
    if (i == 0 && j == n) return {0, element[2], 0, 0};
    // Edge from vertex va to vertex vb, k steps from va.
    auto on_edge = [n](int va, int vb, int k) -> SubNodeKey {
      return va < vb ? SubNodeKey{1, va, vb, k} : SubNodeKey{1, vb, va, n - k};
    };
    if (j == 0) return on_edge(element[0], element[1], i);
    if (i + j == n) return on_edge(element[1], element[2], j);
    if (i == 0) return on_edge(element[2], element[0], n - j);
    return {2, e_, i, j};
  }

  const TriangleMesh& mesh_;
  int n_;
  int e_ = -1;                      // the current element
  const ElementNodes* x_ = nullptr;  // its node positions
  std::vector<int> ids_;            // its sub-grid nodes' global indices (-1: not looked up yet)
  std::unordered_map<SubNodeKey, int, SubNodeKeyHash> node_ids_;
  std::vector<Vector3d> positions_;
};

/// The intersection segments of the subdivided mesh with z = 0, as a successor map on the
/// trace points (one point per crossed sub-edge).
class SectionBuilder {
 public:
  SectionBuilder(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int n)
      : mesh_(mesh), nodes_(nodes), n_(n), grid_(mesh, n) {}

  void add_element(int e) {
    x_ = element_nodes(mesh_, nodes_, e);
    if (!may_cross(x_.row(2))) return;
    e_ = e;
    grid_.set_element(e, x_);
    const int n = n_;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i + j < n; ++i) {
        // "Up" sub-triangle, counterclockwise in (xi, eta) like the element itself.
        add_sub_triangle({i, j}, {i + 1, j}, {i, j + 1});
        // "Down" sub-triangle, also counterclockwise.
        if (i + j + 2 <= n) add_sub_triangle({i + 1, j}, {i + 1, j + 1}, {i, j + 1});
      }
    }
  }

  /// The trace points and, for each, the index of the next one along the oriented section
  /// (-1 where none: an open trace).
  const std::vector<Vector2d>& points() const { return points_; }
  const std::vector<int>& next() const { return next_; }
  const std::vector<int>& in_degree() const { return in_degree_; }

 private:
  using GridPoint = SubGridNodes::GridPoint;

  /// False when z stays on one side of the plane over the whole element: the Bezier control
  /// values of a quadratic triangle (the vertex values and 2 z_mid - (z_a + z_b)/2 per edge)
  /// bound it. A margin of round-off keeps elements whose bound touches 0.
  static bool may_cross(const Eigen::Matrix<double, 1, 6>& z) {
    const std::array<double, 6> control = {z(0), z(1), z(2), 2.0 * z(3) - 0.5 * (z(0) + z(1)),
                                           2.0 * z(4) - 0.5 * (z(1) + z(2)),
                                           2.0 * z(5) - 0.5 * (z(2) + z(0))};
    const auto [lo, hi] = std::minmax_element(control.begin(), control.end());
    const double margin = 1e-12 * std::max(std::abs(*lo), std::abs(*hi));
    return *lo <= margin && *hi >= -margin;
  }

  bool above(int id) const { return grid_.position(id).z() >= 0.0; }

  /// The trace point on the sub-edge p-q (whose end nodes lie on opposite sides), computed once
  /// per sub-edge: along a straight line in (xi, eta) the element's position is quadratic in the
  /// line parameter t, so z(t) = 0 is solved on the curved surface (plane_crossing; the end values
  /// are the shared node values, so every element sees the same sign change).
  int crossing(GridPoint p, GridPoint q) {
    int a = grid_.id(p);
    int b = grid_.id(q);
    if (a > b) {
      std::swap(a, b);
      std::swap(p, q);
    }
    const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
    const auto [it, inserted] = crossing_ids_.try_emplace(key, static_cast<int>(points_.size()));
    if (!inserted) return it->second;

    const Vector3d xm = element_point(x_, 0.5 * (p[0] + q[0]) / n_, 0.5 * (p[1] + q[1]) / n_);
    const Vector3d point = plane_crossing(grid_.position(a), xm, grid_.position(b));
    points_.emplace_back(point.x(), point.y());
    next_.push_back(-1);
    in_degree_.push_back(0);
    return it->second;
  }

  /// The oriented segment of one counterclockwise sub-triangle: walking its edges in order, it
  /// runs from the crossing on the edge that goes from above to below the plane to the crossing
  /// on the edge that comes back above. With dx/dxi x dx/deta pointing out of the capsule this
  /// is counterclockwise seen from +z (the direction e_z x n).
  void add_sub_triangle(GridPoint p0, GridPoint p1, GridPoint p2) {
    const std::array<GridPoint, 3> p = {p0, p1, p2};
    std::array<bool, 3> up{};
    for (std::size_t k = 0; k < 3; ++k) up[k] = above(grid_.id(p[k]));
    if (up[0] == up[1] && up[1] == up[2]) return;
    int start = -1;
    int end = -1;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t k1 = (k + 1) % 3;
      if (up[k] && !up[k1]) start = crossing(p[k], p[k1]);
      if (!up[k] && up[k1]) end = crossing(p[k], p[k1]);
    }
    if (next_[static_cast<std::size_t>(start)] != -1) {
      throw std::invalid_argument(
          "z0_trace: the mesh is not a closed, consistently oriented surface (element " +
          std::to_string(e_) + " repeats a trace segment)");
    }
    next_[static_cast<std::size_t>(start)] = end;
    ++in_degree_[static_cast<std::size_t>(end)];
  }

  const TriangleMesh& mesh_;
  const Eigen::Matrix3Xd& nodes_;
  int n_;
  int e_ = -1;      // current element
  ElementNodes x_;  // its node positions
  SubGridNodes grid_;
  std::unordered_map<std::uint64_t, int> crossing_ids_;
  std::vector<Vector2d> points_;
  std::vector<int> next_;
  std::vector<int> in_degree_;
};

/// Twice the signed area of a closed polygon (> 0 when counterclockwise).
double twice_signed_area(const std::vector<Vector2d>& poly) {
  double s = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vector2d& p = poly[i];
    const Vector2d& q = poly[(i + 1) % poly.size()];
    s += p.x() * q.y() - q.x() * p.y();
  }
  return s;
}

/// The loop without consecutive points closer than `tol` (the plane through nodes gives
/// zero-length segments), the closing pair included.
std::vector<Vector2d> merge_coincident(const std::vector<Vector2d>& loop, double tol) {
  std::vector<Vector2d> out;
  for (const Vector2d& p : loop) {
    if (out.empty() || (p - out.back()).norm() > tol) out.push_back(p);
  }
  while (out.size() > 1 && (out.back() - out.front()).norm() <= tol) out.pop_back();
  return out;
}

/// phi wrapped into (-pi, pi].
double wrap_angle(double phi) {
  constexpr double pi = std::numbers::pi;
  phi = std::remainder(phi, 2.0 * pi);
  return phi <= -pi ? phi + 2.0 * pi : phi;
}

/// The extremum of r(phi) near the discrete extremum at point i, refined by the parabola
/// through points i-1, i, i+1 (phi measured from phi_i). Returns {r, phi}; the discrete values
/// when the neighbours do not bracket phi_i in angle or the parabola bends the wrong way.
std::pair<double, double> refine_extremum(const std::vector<double>& r, const std::vector<double>& phi,
                                          std::size_t i, bool maximum) {
  const std::size_t n = r.size();
  const std::size_t im = (i + n - 1) % n;
  const std::size_t ip = (i + 1) % n;
  const double xm = wrap_angle(phi[im] - phi[i]);
  const double xp = wrap_angle(phi[ip] - phi[i]);
  if (!(xm < 0.0 && xp > 0.0)) return {r[i], phi[i]};
  // r(x) = r0 + b x + a x^2 through (xm, r_m), (0, r0), (xp, r_p): divided differences.
  const double d_m = (r[i] - r[im]) / (-xm);
  const double d_p = (r[ip] - r[i]) / xp;
  const double a = (d_p - d_m) / (xp - xm);
  const double b = d_m - a * xm;
  if (maximum ? !(a < 0.0) : !(a > 0.0)) return {r[i], phi[i]};
  const double x_star = std::clamp(-b / (2.0 * a), xm, xp);
  return {r[i] + b * x_star + a * x_star * x_star, phi[i] + x_star};
}

}  // namespace

std::vector<Vector2d> z0_trace(const TriangleMesh& mesh, int subdivisions) {
  return z0_trace(mesh, mesh.nodes, subdivisions);
}

std::vector<Vector2d> z0_trace(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int subdivisions) {
  if (subdivisions < 1) {
    throw std::invalid_argument("z0_trace: subdivisions must be >= 1 (got " +
                                std::to_string(subdivisions) + ")");
  }
  if (nodes.cols() != mesh.node_count()) {
    throw std::invalid_argument("z0_trace: nodes has " + std::to_string(nodes.cols()) +
                                " columns, the mesh " + std::to_string(mesh.node_count()) + " nodes");
  }
  for (const std::array<int, 6>& element : mesh.elements) {
    for (const int node : element) {
      if (node < 0 || node >= mesh.node_count()) {
        throw std::invalid_argument("z0_trace: an element holds node " + std::to_string(node) +
                                    ", outside [0, " + std::to_string(mesh.node_count()) + ")");
      }
    }
  }
  SectionBuilder builder(mesh, nodes, subdivisions);
  for (int e = 0; e < mesh.element_count(); ++e) builder.add_element(e);
  const std::vector<Vector2d>& points = builder.points();
  const std::vector<int>& next = builder.next();
  const std::vector<int>& in_degree = builder.in_degree();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (next[i] < 0 || in_degree[i] != 1) {
      throw std::invalid_argument(
          "z0_trace: the z = 0 trace is not closed (the mesh is open or inconsistently oriented "
          "where it crosses z = 0)");
    }
  }

  // Follow the successor map around each loop; keep the loop of largest area.
  std::vector<bool> visited(points.size(), false);
  std::vector<Vector2d> best;
  double best_area = -1.0;
  for (std::size_t start = 0; start < points.size(); ++start) {
    if (visited[start]) continue;
    std::vector<Vector2d> loop;
    for (std::size_t i = start; !visited[i]; i = static_cast<std::size_t>(next[i])) {
      visited[i] = true;
      loop.push_back(points[i]);
    }
    Vector2d lo = loop.front();
    Vector2d hi = loop.front();
    for (const Vector2d& p : loop) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // Points closer than this relative to the loop's size are one point.
    constexpr double kMergeRelative = 1e-10;
    loop = merge_coincident(loop, kMergeRelative * (hi - lo).norm());
    const double area = std::abs(twice_signed_area(loop));
    if (loop.size() >= 3 && area > best_area) {
      best_area = area;
      best = std::move(loop);
    }
  }
  if (!best.empty() && twice_signed_area(best) < 0.0) std::reverse(best.begin(), best.end());
  return best;
}

Vector2d trace_centroid(const std::vector<Vector2d>& trace) {
  if (trace.empty()) throw std::invalid_argument("trace_centroid: the trace is empty");
  double twice_area = 0.0;
  Vector2d moment = Vector2d::Zero();
  Vector2d mean = Vector2d::Zero();
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const Vector2d& p = trace[i];
    const Vector2d& q = trace[(i + 1) % trace.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    twice_area += cross;
    moment += cross * (p + q);
    mean += p;
  }
  mean /= static_cast<double>(trace.size());
  // A degenerate (zero-area) polygon has no area centroid: use the mean of its points.
  Vector2d extent = Vector2d::Zero();
  for (const Vector2d& p : trace) extent = extent.cwiseMax((p - mean).cwiseAbs());
  if (std::abs(twice_area) <= 1e-14 * extent.squaredNorm()) return mean;
  return moment / (3.0 * twice_area);
}

TraceMeasures trace_measures(const std::vector<Vector2d>& trace) {
  if (trace.size() < 3) {
    throw std::invalid_argument("trace_measures: the trace has " + std::to_string(trace.size()) +
                                " points (at least 3 needed)");
  }
  const Vector2d c = trace_centroid(trace);
  const std::size_t n = trace.size();
  std::vector<double> r(n);
  std::vector<double> phi(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d d = trace[i] - c;
    r[i] = d.norm();
    phi[i] = std::atan2(d.y(), d.x());
  }
  const std::size_t i_max = static_cast<std::size_t>(std::max_element(r.begin(), r.end()) - r.begin());
  const std::size_t i_min = static_cast<std::size_t>(std::min_element(r.begin(), r.end()) - r.begin());
  const auto [A, phi_A] = refine_extremum(r, phi, i_max, true);
  const double B = refine_extremum(r, phi, i_min, false).first;

  TraceMeasures m;
  m.A = A;
  m.B = B;
  m.D_xy = A + B > 0.0 ? (A - B) / (A + B) : 0.0;
  // The long axis has two ends: reduce its angle modulo 180 degrees into (-90, 90].
  double theta = std::remainder(phi_A * 180.0 / std::numbers::pi, 180.0);  // [-90, 90]
  if (theta <= -90.0) theta += 180.0;
  m.theta_xy = theta;
  return m;
}

void write_trace_csv(const std::filesystem::path& path, const std::vector<Vector2d>& trace) {
  std::vector<std::vector<double>> rows;
  rows.reserve(trace.size());
  for (const Vector2d& p : trace) rows.push_back({p.x(), p.y()});
  write_csv(path, {"x", "y"}, rows);
}

}  // namespace bendcap::threed
