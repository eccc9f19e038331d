#include "threed/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/reference_shapes.hpp"

namespace bendcap::threed {
namespace {

using Face = std::array<int, 3>;

/// Vertex positions on the unit sphere, grown by midpoint insertion; each edge's midpoint is made
/// once and shared by the two faces that hold the edge.
class SphereVertices {
 public:
  int add(const Eigen::Vector3d& p) {
    points_.push_back(p.normalized());
    return static_cast<int>(points_.size()) - 1;
  }
  /// The index of the radially projected midpoint of edge (a, b), made on first request.
  int midpoint(int a, int b) {
    const std::pair<int, int> key = std::minmax(a, b);
    auto [it, inserted] = midpoints_.try_emplace(key, -1);
    if (inserted) it->second = add(points_[a] + points_[b]);
    return it->second;
  }
  void forget_midpoints() { midpoints_.clear(); }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector3d> points_;
  std::map<std::pair<int, int>, int> midpoints_;
};

}  // namespace

TriangleMesh unit_sphere_mesh(int level) {
  if (level < 0 || level > kMaxLevel)
    throw std::invalid_argument("discretization.level must be in 0.." + std::to_string(kMaxLevel) + " (got " +
                                std::to_string(level) + ")");
  // The regular octahedron (section 5 of [Pozrikidis2001]), faces counter-clockwise seen from outside.
  SphereVertices vertices;
  // Vertices 0, 1, 2 = +x, +y, +z; 3, 4, 5 = -x, -y, -z.
  for (double sign : {1.0, -1.0})
    for (int axis = 0; axis < 3; ++axis) vertices.add(sign * Eigen::Vector3d::Unit(axis));
  std::vector<Face> faces = {{0, 1, 2}, {1, 3, 2}, {3, 4, 2}, {4, 0, 2}, {1, 0, 5}, {3, 1, 5}, {4, 3, 5}, {0, 4, 5}};

  // Each subdivision splits a face into four; the children keep the parent's orientation.
  for (int l = 0; l < level; ++l) {
    std::vector<Face> children;
    children.reserve(4 * faces.size());
    for (const auto& [a, b, c] : faces) {
      const int ab = vertices.midpoint(a, b), bc = vertices.midpoint(b, c), ca = vertices.midpoint(c, a);
      children.insert(children.end(), {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}});
    }
    faces = std::move(children);
    vertices.forget_midpoints();
  }

  // The six-node elements: the final faces' vertices plus one node at each edge's projected midpoint.
  TriangleMesh mesh;
  mesh.elements.reserve(faces.size());
  for (const auto& [a, b, c] : faces)
    mesh.elements.push_back({a, b, c, vertices.midpoint(a, b), vertices.midpoint(b, c), vertices.midpoint(c, a)});

  const std::vector<Eigen::Vector3d>& points = vertices.points();
  mesh.nodes.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) mesh.nodes.col(static_cast<Eigen::Index>(i)) = points[i];

  mesh.node_elements.resize(points.size());
  for (int e = 0; e < mesh.element_count(); ++e)
    for (int k = 0; k < 6; ++k) mesh.node_elements[mesh.elements[e][k]].emplace_back(e, k);
  return mesh;
}

TriangleMesh capsule_mesh(const ShapeParams& shape, int level) {
  TriangleMesh mesh = unit_sphere_mesh(level);
  const ReferenceShape reference(shape);
  // Rotation about x, then y, then z: R = Rz Ry Rx.
  const auto radians = [&](int axis) { return shape.rotation[axis] * std::numbers::pi / 180.0; };
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(radians(2), Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(radians(1), Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(radians(0), Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  for (int i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Vector3d p = mesh.nodes.col(i);
    // theta from the pole of smallest x; clamp before acos (p is unit only to rounding).
    const double theta = std::acos(std::clamp(-p(0), -1.0, 1.0));
    const double phi = std::atan2(p(2), p(1));
    mesh.nodes.col(i) = rotation * reference.surface(theta, phi);
  }
  return mesh;
}

Eigen::Matrix<double, 3, 6> shape_functions(double xi, double eta) {
  Eigen::Matrix<double, 3, 6, Eigen::RowMajor> N;
  shape_function_values(xi, eta, N.row(0).data(), N.row(1).data(), N.row(2).data());
  return N;
}

Eigen::Matrix<double, 3, 6> element_nodes(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int e) {
  Eigen::Matrix<double, 3, 6> X;
  for (int k = 0; k < 6; ++k) X.col(k) = nodes.col(mesh.elements[e][k]);
  return X;
}

Eigen::Matrix<double, 3, 6> element_nodes(const TriangleMesh& mesh, int e) { return element_nodes(mesh, mesh.nodes, e); }

std::vector<int> z_mirror_nodes(const TriangleMesh& mesh) {
  // Match nodes by their coordinates rounded to a tolerance relative to the mesh size.
  const double tolerance = 1e-9 * std::max(1.0, mesh.nodes.cwiseAbs().maxCoeff());
  auto key = [&](const Eigen::Vector3d& p) {
    return std::array<long long, 3>{std::llround(p(0) / tolerance), std::llround(p(1) / tolerance),
                                    std::llround(p(2) / tolerance)};
  };
  std::map<std::array<long long, 3>, int> index;
  for (int i = 0; i < mesh.node_count(); ++i) index.emplace(key(mesh.nodes.col(i)), i);
  std::vector<int> mirror(mesh.node_count());
  for (int i = 0; i < mesh.node_count(); ++i) {
    Eigen::Vector3d image = mesh.nodes.col(i);
    image(2) = -image(2);
    const auto found = index.find(key(image));
    if (found == index.end())
      throw std::invalid_argument("z_mirror_nodes: node " + std::to_string(i) + " has no mirror image about z = 0");
    mirror[i] = found->second;
  }
  return mirror;
}

}  // namespace bendcap::threed
