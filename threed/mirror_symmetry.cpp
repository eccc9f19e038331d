#include "threed/mirror_symmetry.hpp"

namespace bendcap::threed {

MirrorSymmetry::MirrorSymmetry(const TriangleMesh& mesh, bool z0) {
  const int n = mesh.node_count();
  source_.resize(n);
  mirrored_.assign(n, false);
  if (!z0) {
    for (int i = 0; i < n; ++i) targets_.push_back(i), source_[i] = i;
    return;
  }
  const std::vector<int> mirror = z_mirror_nodes(mesh);
  std::vector<int> target_of(n, -1);
  for (int i = 0; i < n; ++i) {
    if (mirror[i] == i) plane_nodes_.push_back(i);
    if (mesh.nodes(2, i) >= 0.0 || mirror[i] == i) {
      target_of[i] = static_cast<int>(targets_.size());
      targets_.push_back(i);
    }
  }
  for (int i = 0; i < n; ++i) {
    mirrored_[i] = target_of[i] < 0;
    source_[i] = mirrored_[i] ? target_of[mirror[i]] : target_of[i];
  }
}

Eigen::Matrix3Xd MirrorSymmetry::to_all_nodes(const Eigen::Matrix3Xd& at_targets) const {
  const int n = static_cast<int>(source_.size());
  Eigen::Matrix3Xd u(3, n);
  for (int i = 0; i < n; ++i) {
    u.col(i) = at_targets.col(source_[i]);
    if (mirrored_[i]) u(2, i) = -u(2, i);
  }
  return u;
}

Eigen::Matrix3Xd MirrorSymmetry::node_velocities(const Eigen::Matrix3Xd& at_targets) const {
  Eigen::Matrix3Xd u = to_all_nodes(at_targets);
  for (int i : plane_nodes_) u(2, i) = 0.0;
  return u;
}

}  // namespace bendcap::threed
