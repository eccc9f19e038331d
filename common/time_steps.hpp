#pragma once
// How a run's times map to whole steps: the step count and length from time.t_end and time.dt,
// the steps between two outputs, and the step of a snapshot time. The time loop and the
// configuration checks share them, so that what the checks accept the loop can do.

#include <algorithm>
#include <cmath>

#include "common/parameters.hpp"

namespace bendcap {

/// The most steps a run may take: t_end / dt beyond this is refused by the configuration checks
/// (a step count must stay far inside a long and exact in a double).
inline constexpr double kMaxSteps = 1e9;

/// Steps needed to reach t_end with steps no longer than dt (at least one). The 1e-9 forgives
/// t_end / dt landing a rounding error above a whole number (0.75 / 5e-4 = 1500.0000000000002).
/// Needs t_end / dt <= kMaxSteps (checked by the configuration); a larger ratio is clamped there.
inline long step_count(double t_end, double dt) {
  const double ratio = std::ceil(t_end / dt - 1e-9);
  return ratio >= 1.0 ? static_cast<long>(std::min(ratio, kMaxSteps)) : 1L;
}

/// The step a run of these parameters uses: t_end / step_count, at most time.dt.
inline double step_length(const TimeParams& time) {
  return time.t_end > 0.0 ? time.t_end / double(step_count(time.t_end, time.dt)) : time.dt;
}

/// Steps between two outputs `interval` apart (output.every, output.checkpoint_every), at least
/// one: an interval beyond the run (any ratio above kMaxSteps, up to 1e300) gives more steps than
/// a run has, so that output comes only where the loop adds it (the first and last rows).
inline long steps_between(double interval, double dt) {
  return std::lround(std::clamp(interval / dt, 1.0, 2.0 * kMaxSteps));
}

/// The step nearest to a snapshot time ts <= t_end.
inline long snapshot_step(double ts, double dt) { return std::lround(ts / dt); }

}  // namespace bendcap
