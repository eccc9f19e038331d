#include "threed/target_chunks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "threed/mesh.hpp"

namespace bendcap::threed {
namespace {

PointField positions_of(const Eigen::Matrix3Xd& nodes) {
  PointField p;
  p.resize(nodes.cols());
  for (int i = 0; i < nodes.cols(); ++i) p.x[i] = nodes(0, i), p.y[i] = nodes(1, i), p.z[i] = nodes(2, i);
  return p;
}

/// The targets within `radius` of `centre`, by a scan of all of them.
std::vector<int> scanned(const PointField& p, const Eigen::Vector3d& centre, double radius) {
  std::vector<int> out;
  for (int t = 0; t < static_cast<int>(p.x.size()); ++t)
    if ((Eigen::Vector3d(p.x[t], p.y[t], p.z[t]) - centre).squaredNorm() < radius * radius) out.push_back(t);
  return out;
}

TEST(TargetChunks, TheSpatialOrderIsAPermutationWhoseChunksAreCompact) {
  const Eigen::Matrix3Xd nodes = unit_sphere_mesh(3).nodes;  // 1026 nodes on the unit sphere
  const PointField p = positions_of(nodes);
  std::vector<int> order = TargetChunks::spatial_order(p);
  // Consecutive targets lie close together: every chunk is a cell of a k-d tree. 16 of the 1026
  // nodes cover 1/64 of the sphere's area, a disk of diameter 0.5 (the sphere's is 2); a cell is
  // longer than it is wide, so the median chunk within 0.6 and the widest within 1.
  std::vector<double> widths;
  for (size_t begin = 0; begin < order.size(); begin += TargetChunks::kChunk) {
    double width = 0.0;
    for (size_t a = begin; a < std::min(order.size(), begin + TargetChunks::kChunk); ++a)
      for (size_t b = a + 1; b < std::min(order.size(), begin + TargetChunks::kChunk); ++b)
        width = std::max(width, (nodes.col(order[a]) - nodes.col(order[b])).norm());
    widths.push_back(width);
  }
  std::sort(widths.begin(), widths.end());
  EXPECT_LT(widths[widths.size() / 2], 0.6);
  EXPECT_LT(widths.back(), 1.0);
  std::sort(order.begin(), order.end());
  std::vector<int> all(nodes.cols());
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(order, all);
}

// The search finds exactly what a scan of every target finds, with the chunks of the order of a
// state and the positions of a distorted one (as the layout check uses them).
TEST(TargetChunks, FindsTheTargetsAScanFinds) {
  const Eigen::Matrix3Xd nodes = unit_sphere_mesh(3).nodes;
  const std::vector<int> order = TargetChunks::spatial_order(positions_of(nodes));
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Matrix3Xd moved = nodes;
  for (int i = 0; i < moved.cols(); ++i) moved.col(i) = 1.2 * moved.col(i) + 0.3 * Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
  const PointField p = positions_of(moved);
  const TargetChunks chunks(p, order);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d centre(1.5 * uniform(random), 1.5 * uniform(random), 1.5 * uniform(random));
    const double radius = 0.05 + 0.5 * (uniform(random) + 1.0);
    std::vector<int> found;
    chunks.for_each_within(centre, radius, [&](int t, const Eigen::Vector3d& x) {
      EXPECT_EQ(x, moved.col(t));
      found.push_back(t);
    });
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, scanned(p, centre, radius)) << "trial " << trial;
  }
}

TEST(TargetChunks, NonFiniteOrCoincidentPositionsAreOrderedAndSearchedWithoutFault) {
  PointField p;
  p.resize(40);
  for (int t = 0; t < 40; ++t) p.x[t] = p.y[t] = p.z[t] = 0.5;  // all in one point: a zero extent
  p.x[7] = std::nan("");
  const std::vector<int> order = TargetChunks::spatial_order(p);
  ASSERT_EQ(order.size(), 40u);
  const TargetChunks chunks(p, order);
  int found = 0;
  chunks.for_each_within(Eigen::Vector3d::Constant(0.5), 0.1, [&](int t, const Eigen::Vector3d&) {
    EXPECT_NE(t, 7);
    ++found;
  });
  EXPECT_EQ(found, 39);
}

}  // namespace
}  // namespace bendcap::threed
