#pragma once
// The eigenvalues of a dense nonsymmetric matrix through LAPACK's dgeev (Hessenberg reduction and
// multishift QR, blocked): what the bench's spectra at level 4 need, 12 294 x 12 294 for law (4.5)
// alone. Eigen's EigenSolver is unblocked and bound by memory traffic: hours at that size, where
// dgeev on an optimised BLAS (OpenBLAS, installed by scripts/install_deps.sh) takes minutes.

#include <Eigen/Core>

namespace bendcap {

/// All eigenvalues of the square matrix A (A itself is not changed). Throws std::runtime_error if
/// the QR iteration fails to converge.
Eigen::VectorXcd dense_eigenvalues(const Eigen::MatrixXd& A);

}  // namespace bendcap
