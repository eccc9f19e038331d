#pragma once
// Convergence order of an error sequence over mesh levels (test helper).

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace bendcap::threed {

/// Least-squares slope of log|error| against log(h), h = 2^-level: the observed order.
inline double observed_order(const std::vector<int>& levels, const std::vector<double>& errors) {
  Eigen::MatrixXd design(levels.size(), 2);
  Eigen::VectorXd log_error(levels.size());
  for (std::size_t k = 0; k < levels.size(); ++k) {
    design(static_cast<Eigen::Index>(k), 0) = 1.0;
    design(static_cast<Eigen::Index>(k), 1) = -levels[k] * std::log(2.0);
    log_error(static_cast<Eigen::Index>(k)) = std::log(std::abs(errors[k]));
  }
  return design.colPivHouseholderQr().solve(log_error)(1);
}

}  // namespace bendcap::threed
