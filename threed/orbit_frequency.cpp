#include "threed/orbit_frequency.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace bendcap::threed {

double orbit_frequency(const Eigen::Matrix2Xd& before, const Eigen::Matrix2Xd& after, double dt,
                       const Eigen::Vector2d& centre, double rate) {
  const Eigen::Index m = before.cols();
  if (m < 3 || after.cols() != m || !(dt > 0.0) || rate == 0.0) return 0.0;
  constexpr double two_pi = 2.0 * std::numbers::pi;
  std::vector<std::pair<double, double>> samples;  // (mid-interval angle in [0, 2 pi), 1 / |omega|)
  samples.reserve(static_cast<size_t>(m));
  int turning = 0;  // the common sense of rotation: +1 counterclockwise, -1 clockwise
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::Vector2d p = before.col(i) - centre, q = after.col(i) - centre;
    const double theta = std::atan2(p.y(), p.x());
    // The turn over the interval, taken as the shorter way round (|turn| < pi).
    const double turn = std::remainder(std::atan2(q.y(), q.x()) - theta, two_pi);
    const int sense = turn > 0.0 ? 1 : (turn < 0.0 ? -1 : 0);
    if (sense == 0 || (turning != 0 && sense != turning)) return 0.0;
    turning = sense;
    double mid = std::fmod(theta + 0.5 * turn, two_pi);
    if (mid < 0.0) mid += two_pi;
    samples.emplace_back(mid, dt / std::abs(turn));
  }
  std::sort(samples.begin(), samples.end());
  double period = 0.0;
  for (size_t j = 0; j < samples.size(); ++j) {
    const auto& [angle, slowness] = samples[j];
    const auto& [next_angle, next_slowness] = samples[(j + 1) % samples.size()];
    const double gap = j + 1 < samples.size() ? next_angle - angle : next_angle + two_pi - angle;
    period += 0.5 * gap * (slowness + next_slowness);
  }
  return 2.0 * two_pi / (std::abs(rate) * period);
}

}  // namespace bendcap::threed
