#include "threed/target_chunks.hpp"

#include <cmath>
#include <limits>
#include <numeric>

namespace bendcap::threed {
namespace {

/// Orders order[begin, end) by recursive bisection: the range is split across the widest extent of
/// its targets at a multiple of kChunk from its start (nth_element), and each half is ordered the
/// same way, down to single chunks. So each chunk is a cell of a k-d tree: compact.
void bisect(const PointField& p, std::vector<int>& order, int begin, int end, int chunk) {
  if (end - begin <= chunk) return;
  const PointArray* axes[3] = {&p.x, &p.y, &p.z};
  int widest = 0;
  double widest_extent = -1.0;
  for (int a = 0; a < 3; ++a) {
    const PointArray& c = *axes[a];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int m = begin; m < end; ++m) lo = std::fmin(lo, c[order[m]]), hi = std::fmax(hi, c[order[m]]);
    if (hi - lo > widest_extent) widest = a, widest_extent = hi - lo;
  }
  const int mid = begin + ((end - begin) / 2 + chunk - 1) / chunk * chunk;  // < end: end - begin > chunk
  const PointArray& c = *axes[widest];
  // A NaN coordinate sorts after every number (still a strict weak order).
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&c](int i, int j) {
    return std::isnan(c[j]) ? !std::isnan(c[i]) : c[i] < c[j];
  });
  bisect(p, order, begin, mid, chunk);
  bisect(p, order, mid, end, chunk);
}

}  // namespace

std::vector<int> TargetChunks::spatial_order(const PointField& positions) {
  std::vector<int> order(positions.x.size());
  std::iota(order.begin(), order.end(), 0);
  bisect(positions, order, 0, static_cast<int>(order.size()), kChunk);
  return order;
}

TargetChunks::TargetChunks(const PointField& positions, const std::vector<int>& order) : order_(order) {
  const int n = static_cast<int>(order_.size());
  x_.resize(n), y_.resize(n), z_.resize(n);
  for (int m = 0; m < n; ++m)
    x_[m] = positions.x[order_[m]], y_[m] = positions.y[order_[m]], z_[m] = positions.z[order_[m]];
  const int chunks = (n + kChunk - 1) / kChunk;
  for (std::vector<double>* v : {&lower_x_, &lower_y_, &lower_z_, &upper_x_, &upper_y_, &upper_z_}) v->resize(chunks);
  // fmin and fmax skip a NaN coordinate: such a target is never within a radius, and its chunk's
  // box stays that of the others.
  for (int k = 0; k < chunks; ++k) {
    const int begin = k * kChunk, end = std::min(n, begin + kChunk);
    lower_x_[k] = lower_y_[k] = lower_z_[k] = std::numeric_limits<double>::infinity();
    upper_x_[k] = upper_y_[k] = upper_z_[k] = -std::numeric_limits<double>::infinity();
    for (int m = begin; m < end; ++m) {
      lower_x_[k] = std::fmin(lower_x_[k], x_[m]), upper_x_[k] = std::fmax(upper_x_[k], x_[m]);
      lower_y_[k] = std::fmin(lower_y_[k], y_[m]), upper_y_[k] = std::fmax(upper_y_[k], y_[m]);
      lower_z_[k] = std::fmin(lower_z_[k], z_[m]), upper_z_[k] = std::fmax(upper_z_[k], z_[m]);
    }
  }
}

}  // namespace bendcap::threed
