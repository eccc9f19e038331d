#pragma once
// The target nodes of the boundary integrals in chunks that lie close together, each with its
// bounding box, for the near-target searches of threed/boundary_integral.cpp: a search skips a
// whole chunk whose box is clear of the ball, and tests the targets of the others one by one. A
// level-4 element has ~130 near targets among 4098, in ~20 of the 257 chunks.

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "threed/stokes_sums.hpp"

namespace bendcap::threed {

class TargetChunks {
 public:
  static constexpr int kChunk = 16;

  /// The targets at `positions` ordered by recursive bisection, so that each chunk of kChunk
  /// consecutive targets is a cell of a k-d tree. An order of one state serves the states near it.
  static std::vector<int> spatial_order(const PointField& positions);

  /// The targets at `positions`, in chunks of kChunk consecutive targets of `order` (a permutation
  /// of the targets, spatial_order of this state or of one near it).
  TargetChunks(const PointField& positions, const std::vector<int>& order);

  /// visit(t, position) for every target t at a distance below `radius` from `centre`, in no
  /// particular order.
  template <class Visit>
  void for_each_within(const Eigen::Vector3d& centre, double radius, Visit&& visit) const {
    const double r2 = radius * radius, cx = centre(0), cy = centre(1), cz = centre(2);
    const int chunks = static_cast<int>(lower_x_.size()), n = static_cast<int>(order_.size());
    // The squared distances from the centre to every box, in one vectorized pass.
    thread_local std::vector<double> box_d2;
    box_d2.resize(chunks);
    const double *lx = lower_x_.data(), *ly = lower_y_.data(), *lz = lower_z_.data();
    const double *ux = upper_x_.data(), *uy = upper_y_.data(), *uz = upper_z_.data();
#pragma omp simd
    for (int k = 0; k < chunks; ++k) {
      const double gx = std::max(std::max(lx[k] - cx, cx - ux[k]), 0.0);
      const double gy = std::max(std::max(ly[k] - cy, cy - uy[k]), 0.0);
      const double gz = std::max(std::max(lz[k] - cz, cz - uz[k]), 0.0);
      box_d2[k] = gx * gx + gy * gy + gz * gz;
    }
    for (int k = 0; k < chunks; ++k) {
      if (!(box_d2[k] < r2)) continue;
      const int end = std::min(n, (k + 1) * kChunk);
      for (int m = k * kChunk; m < end; ++m) {
        const Eigen::Vector3d x(x_[m], y_[m], z_[m]);
        if ((x - centre).squaredNorm() < r2) visit(order_[m], x);
      }
    }
  }

 private:
  std::vector<int> order_;
  std::vector<double> x_, y_, z_;  // the positions in the order
  // The chunks' bounding boxes, structure of arrays.
  std::vector<double> lower_x_, lower_y_, lower_z_, upper_x_, upper_y_, upper_z_;
};

}  // namespace bendcap::threed
