#pragma once
// Successive substitution for the second-kind equation (2.2) of [Pozrikidis2001], the paper's
// method for lambda != 1 (section 5): u <- b + K u, written for the system (I - K) u = b.
// It converges when the spectral radius of K is below 1, which holds for eq. (2.2) except for the
// rigid-motion eigenvalue at lambda -> 0 (bubbles); GMRES (common/gmres.hpp) converges much faster.

#include <Eigen/Core>

#include "common/gmres.hpp"

namespace bendcap::threed {

/// Iterates x <- b + K x from the initial x until |x_new - x| <= tolerance |x_new|, at most
/// max_iterations times. The report's residual is the relative true residual |b - (I - K) x| / |b|.
SolveReport successive_substitution(const LinearOperator& K, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                    double tolerance = 1e-10, int max_iterations = 2000);

}  // namespace bendcap::threed
