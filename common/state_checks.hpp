#pragma once
// The checks the time loop makes on the state after every step. They must survive optimised
// builds: with -ffast-math (or -ffinite-math-only) the compiler may assume that no value is NaN
// or infinite and delete std::isfinite tests, so such flags are refused here at compile time.

#include <Eigen/Core>
#include <cmath>
#include <string>

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "bendcap must not be built with -ffast-math or -ffinite-math-only: the NaN checks of the time loop rely on IEEE semantics"
#endif

namespace bendcap {

/// The index of the first entry of v that is NaN or infinite, or -1 when all are finite.
/// (An explicit std::isfinite loop, not Eigen's allFinite(), whose x - x == 0 trick is the kind
/// of test an optimiser may fold away.)
inline Eigen::Index first_non_finite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return i;
  }
  return -1;
}

/// "" when |volume / initial - 1| <= limit, else a description of the change. NaN fails.
inline std::string volume_trouble(double volume, double initial, double limit) {
  const double change = std::abs(volume / initial - 1.0);
  if (change <= limit) return "";
  return "runaway volume change: the volume changed by " + std::to_string(100.0 * change) +
         " % (time.volume_change_limit = " + std::to_string(100.0 * limit) + " %)";
}

}  // namespace bendcap
