#include "threed/load_smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "threed/tests/observed_order.hpp"

namespace bendcap::threed {
namespace {

TEST(LoadSmoothing, NeighboursAreMutualAndExcludeTheNodeItself) {
  const TriangleMesh mesh = unit_sphere_mesh(2);
  const std::vector<std::vector<int>> nb = element_neighbours(mesh);
  for (int i = 0; i < mesh.node_count(); ++i) {
    EXPECT_FALSE(std::binary_search(nb[i].begin(), nb[i].end(), i));
    for (int j : nb[i]) EXPECT_TRUE(std::binary_search(nb[j].begin(), nb[j].end(), i)) << i << " " << j;
  }
}

TEST(LoadSmoothing, KeepsAConstantField) {
  const TriangleMesh mesh = unit_sphere_mesh(2);
  const Eigen::MatrixXd f = Eigen::MatrixXd::Constant(3, mesh.node_count(), 2.5);
  EXPECT_LT((smooth_over_neighbours(element_neighbours(mesh), 0.5, f) - f).cwiseAbs().maxCoeff(), 1e-14);
}

// The change of a smooth field, f = x^2 - y^2 + z on the unit sphere, falls with the level, but at
// first order or so in the largest value (measured 0.114, 0.042, 0.017 at levels 2-4, order 1.4:
// the stencils are not symmetric about every node of the subdivided octahedron), faster in the
// mean (0.042, 0.013, 0.0037: factors 3.3 and 3.5, order 1.76, tending to 2); the velocity, an
// integral of the load, changes less (docs/bending_stability.md).
TEST(LoadSmoothing, ChangesASmoothFieldLessAsTheMeshIsRefined) {
  std::vector<int> levels;
  std::vector<double> largest, mean;
  for (int level = 2; level <= 4; ++level) {
    const TriangleMesh mesh = unit_sphere_mesh(level);
    Eigen::MatrixXd f(1, mesh.node_count());
    for (int i = 0; i < mesh.node_count(); ++i) {
      const Eigen::Vector3d x = mesh.nodes.col(i);
      f(0, i) = x(0) * x(0) - x(1) * x(1) + x(2);
    }
    const Eigen::MatrixXd change = smooth_over_neighbours(element_neighbours(mesh), 0.5, f) - f;
    levels.push_back(level);
    largest.push_back(change.cwiseAbs().maxCoeff());
    mean.push_back(change.cwiseAbs().mean());
    std::printf("    level %d: change largest %.3e, mean %.3e\n", level, largest.back(), mean.back());
  }
  EXPECT_GT(observed_order(levels, largest), 1.2);
  EXPECT_GT(observed_order(levels, mean), 1.6);
}

// The mesh-scale mode: +1 at the vertices, -1 at the mid-edge nodes. One sweep with alpha = 0.5
// leaves a third of it at a regular vertex (its neighbours: 6 vertices, 12 mid-edge nodes) and half
// at a mid-edge node (4 and 4): the part of the load the node-wise derivatives let grow.
TEST(LoadSmoothing, DampsTheVertexMidEdgeModeAtLeastByHalf) {
  const TriangleMesh mesh = unit_sphere_mesh(3);
  Eigen::MatrixXd f(1, mesh.node_count());
  for (int i = 0; i < mesh.node_count(); ++i) f(0, i) = mesh.node_elements[i].front().second < 3 ? 1.0 : -1.0;
  const Eigen::MatrixXd smoothed = smooth_over_neighbours(element_neighbours(mesh), 0.5, f);
  EXPECT_LE(smoothed.cwiseAbs().maxCoeff(), 0.5 + 1e-12);
}

}  // namespace
}  // namespace bendcap::threed
