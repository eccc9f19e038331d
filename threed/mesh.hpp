#pragma once
// The 3D surface mesh: six-node curved triangles from a regular octahedron subdivided `level`
// times (section 5 of [Pozrikidis2001]; level 3: 512 elements, 1026 nodes), mapped onto a
// reference shape of common/reference_shapes.hpp, optionally rotated.
//
// Element node order (local index): vertices 0, 1, 2, then mid-edge nodes 3 (edge 0-1),
// 4 (edge 1-2), 5 (edge 2-0). Local coordinates (xi, eta) in the unit triangle: vertex 0 at
// (0, 0), vertex 1 at (1, 0), vertex 2 at (0, 1); elements are oriented so that
// dx/dxi x dx/deta points out of the capsule. Positions vary quadratically over an element
// (the standard six-node shape functions).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "common/parameters.hpp"

namespace bendcap::threed {

struct TriangleMesh {
  Eigen::Matrix3Xd nodes;                    ///< [3 x n_nodes] node positions
  std::vector<std::array<int, 6>> elements;  ///< six node indices per element (order above)
  /// For each node: the (element, local index 0..5) pairs that hold it.
  std::vector<std::vector<std::pair<int, int>>> node_elements;

  int node_count() const { return static_cast<int>(nodes.cols()); }
  int element_count() const { return static_cast<int>(elements.size()); }
};

/// The finest subdivision level of the octahedron.
inline constexpr int kMaxLevel = 5;
/// The nodes of the mesh at `level`: 16 * 4^level + 2.
constexpr long mesh_node_count(int level) { return 16L * (1L << (2 * level)) + 2; }

/// The subdivided octahedron on the unit sphere (every node projected radially onto it):
/// 8 * 4^level elements, mesh_node_count(level) nodes. level in 0..kMaxLevel.
TriangleMesh unit_sphere_mesh(int level);

/// The mesh of the [shape] section: each node p of unit_sphere_mesh mapped to
/// ReferenceShape::surface(theta, phi) with theta = acos(-p_x), phi = atan2(p_z, p_y), then rotated
/// by shape.rotation (degrees about x, then y, then z). Connectivity is unchanged.
TriangleMesh capsule_mesh(const ShapeParams& shape, int level);

/// Quadratic shape functions of the six-node triangle at (xi, eta) and their derivatives:
/// rows 0, 1, 2 = value, d/dxi, d/deta; columns = local nodes 0..5.
Eigen::Matrix<double, 3, 6> shape_functions(double xi, double eta);

/// The same values as plain arrays (for vectorized loops over points): N[k], dN/dxi[k], dN/deta[k].
inline void shape_function_values(double xi, double eta, double N[6], double N_xi[6], double N_eta[6]) {
  const double zeta = 1.0 - xi - eta;
  // Values: vertices zeta(2 zeta - 1), xi(2 xi - 1), eta(2 eta - 1); mid-edge 4 xi zeta, 4 xi eta, 4 eta zeta.
  N[0] = zeta * (2.0 * zeta - 1.0), N[1] = xi * (2.0 * xi - 1.0), N[2] = eta * (2.0 * eta - 1.0);
  N[3] = 4.0 * xi * zeta, N[4] = 4.0 * xi * eta, N[5] = 4.0 * eta * zeta;
  N_xi[0] = 1.0 - 4.0 * zeta, N_xi[1] = 4.0 * xi - 1.0, N_xi[2] = 0.0;
  N_xi[3] = 4.0 * (zeta - xi), N_xi[4] = 4.0 * eta, N_xi[5] = -4.0 * eta;
  N_eta[0] = 1.0 - 4.0 * zeta, N_eta[1] = 0.0, N_eta[2] = 4.0 * eta - 1.0;
  N_eta[3] = -4.0 * xi, N_eta[4] = 4.0 * xi, N_eta[5] = 4.0 * (zeta - eta);
}

/// Local coordinates (xi, eta) of the six local nodes.
constexpr std::array<std::array<double, 2>, 6> kLocalNodeCoordinates = {
    {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {0.5, 0.0}, {0.5, 0.5}, {0.0, 0.5}}};

/// The positions of an element's six nodes, one a column.
using ElementNodes = Eigen::Matrix<double, 3, 6>;

/// The [3 x 6] node positions of element e.
ElementNodes element_nodes(const TriangleMesh& mesh, int e);

/// The [3 x 6] positions of the nodes of element e in the state `nodes` [3 x n_nodes] (same
/// connectivity, other positions: a deformed capsule).
ElementNodes element_nodes(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int e);

/// For a mesh symmetric about the plane z = 0: the index of each node's mirror image
/// (x, y, -z); nodes on the plane are their own mirror. Throws std::invalid_argument naming a node
/// without a mirror (to 1e-9 relative to the mesh size).
std::vector<int> z_mirror_nodes(const TriangleMesh& mesh);

}  // namespace bendcap::threed
