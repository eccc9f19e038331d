#pragma once
// The z = 0 mirror symmetry of the 3D solver (discretization.symmetry = "z0"): the boundary
// integrals are collocated only at the targets, the nodes with z >= 0, and every other node takes
// the velocity of its mirror image with the z part reversed. Without the symmetry every node is a
// target. Exact for shapes and flows symmetric about z = 0 (config_validate refuses the others).

#include <Eigen/Core>
#include <vector>

#include "threed/mesh.hpp"

namespace bendcap::threed {

class MirrorSymmetry {
 public:
  /// z0: the mesh's mirror pairs (z_mirror_nodes); otherwise the identity.
  MirrorSymmetry(const TriangleMesh& mesh, bool z0);

  /// The nodes where the boundary integrals are collocated, in the order of values "at_targets".
  const std::vector<int>& targets() const { return targets_; }

  /// Values at all nodes [3 x n] from values at the targets [3 x T]: a mirrored node takes its
  /// image's value times diag(1, 1, -1).
  Eigen::Matrix3Xd to_all_nodes(const Eigen::Matrix3Xd& at_targets) const;
  /// The node velocities from those at the targets: to_all_nodes, and no z part on z = 0, where
  /// a node is its own image.
  Eigen::Matrix3Xd node_velocities(const Eigen::Matrix3Xd& at_targets) const;

 private:
  std::vector<int> targets_;
  std::vector<int> source_;       // per node: the target whose value it takes
  std::vector<bool> mirrored_;    // per node: with the z part reversed
  std::vector<int> plane_nodes_;  // z0: the nodes on z = 0
};

}  // namespace bendcap::threed
