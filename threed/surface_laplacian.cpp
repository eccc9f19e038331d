#include "threed/surface_laplacian.hpp"

#include <Eigen/Geometry>
#include <limits>

namespace bendcap::threed {
namespace {

// The four flat triangles of a six-node element (local node order of threed/mesh.hpp), each
// oriented as the element.
constexpr int kSubTriangles[4][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}};

}  // namespace

Eigen::MatrixXd laplace_beltrami(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const Eigen::MatrixXd& fields) {
  const int n = mesh.node_count();
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(fields.rows(), n);  // sum_j w_ij (f_j - f_i)
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n);                 // Voronoi areas A_i
  for (const std::array<int, 6>& element : mesh.elements) {
    for (const auto& sub : kSubTriangles) {
      const int v[3] = {element[sub[0]], element[sub[1]], element[sub[2]]};
      // At corner k: the edge vectors to the other two corners, the cotangent of the angle there.
      double cot[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d a = nodes.col(v[(k + 1) % 3]) - nodes.col(v[k]);
        const Eigen::Vector3d b = nodes.col(v[(k + 2) % 3]) - nodes.col(v[k]);
        cot[k] = a.dot(b) / a.cross(b).norm();  // inf or NaN for a degenerate triangle: NaN results
      }
      for (int k = 0; k < 3; ++k) {
        // The edge (i, j) opposite corner k has the weight cot / 2 of the angle at k, and gives
        // i and j each the part |x_i - x_j|^2 cot / 8 of the triangle nearer to them (Voronoi).
        const int i = v[(k + 1) % 3], j = v[(k + 2) % 3];
        const double w = 0.5 * cot[k];
        sum.col(i) += w * (fields.col(j) - fields.col(i));
        sum.col(j) += w * (fields.col(i) - fields.col(j));
        const double share = cot[k] * (nodes.col(i) - nodes.col(j)).squaredNorm() / 8.0;
        area(i) += share, area(j) += share;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!(area(i) > 0.0)) return Eigen::MatrixXd::Constant(fields.rows(), n, std::numeric_limits<double>::quiet_NaN());
    sum.col(i) /= area(i);
  }
  return sum;
}

}  // namespace bendcap::threed
