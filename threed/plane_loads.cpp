#include "threed/plane_loads.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/output.hpp"

namespace bendcap::threed {

std::vector<int> nodes_on_plane_z0(const TriangleMesh& mesh) {
  // The mapping onto the reference shape leaves the plane's nodes at |z| ~ 1e-16 of the size.
  const double tolerance = 1e-12 * mesh.nodes.cwiseAbs().maxCoeff();
  std::vector<int> plane;
  for (int i = 0; i < mesh.node_count(); ++i)
    if (std::abs(mesh.nodes(2, i)) <= tolerance) plane.push_back(i);
  return plane;
}

void write_plane_loads_csv(const std::filesystem::path& file, const Eigen::Matrix3Xd& nodes, const MembraneLoads& loads,
                           const std::vector<int>& plane_nodes, const Eigen::Vector2d& centre) {
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  std::vector<std::vector<double>> rows;
  for (int i : plane_nodes) {
    const Eigen::Vector3d t = e_z.cross(loads.normals.col(i)).normalized();
    double theta = std::atan2(nodes(1, i) - centre.y(), nodes(0, i) - centre.x()) * 180.0 / std::numbers::pi;
    if (theta < 0.0) theta += 360.0;
    rows.push_back({theta, nodes(0, i), nodes(1, i), t.dot(loads.tau[i] * t), e_z.dot(loads.tau[i] * e_z),
                    loads.q.col(i).dot(t)});
  }
  std::sort(rows.begin(), rows.end());
  write_csv(file, {"theta", "x", "y", "tau_xy", "tau_z", "q_s"}, rows);
}

}  // namespace bendcap::threed
