#include "axisym/double_layer_operator.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace bendcap::axisym {
namespace {

// Rows a task: whole cache lines of the result, and enough work per task to pay for its scheduling.
constexpr Eigen::Index kInterpolationBlock = 64, kProductBlock = 32;

Eigen::Index blocks(Eigen::Index rows, Eigen::Index block) { return (rows + block - 1) / block; }

}  // namespace

DoubleLayerOperator::DoubleLayerOperator(RowMajorMatrix near_far, const Eigen::MatrixXd& even,
                                         const Eigen::MatrixXd& odd)
    : near_far_(std::move(near_far)), even_(&even), odd_(&odd) {
  const Eigen::Index n = even.cols(), P = even.rows();
  if (odd.rows() != P || odd.cols() != n || near_far_.rows() != 2 * n || near_far_.cols() != 2 * n + 2 * P)
    throw std::invalid_argument("DoubleLayerOperator: the factors' sizes do not match");
}

Eigen::VectorXd DoubleLayerOperator::operator()(const Eigen::VectorXd& u) const {
  const Eigen::Index n = even_->cols(), P = even_->rows();
  // [u; E_even u_x; E_odd u_sigma]: the vector [Near | Far] acts on.
  Eigen::VectorXd stacked(2 * n + 2 * P);
  stacked.head(2 * n) = u;
  Eigen::VectorXd out(2 * n);
  const Eigen::Index interpolation_blocks = blocks(P, kInterpolationBlock);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (Eigen::Index b = 0; b < 2 * interpolation_blocks; ++b) {
      const bool radial = b >= interpolation_blocks;  // the odd (sigma) half
      const Eigen::Index first = (b % interpolation_blocks) * kInterpolationBlock;
      const Eigen::Index count = std::min(kInterpolationBlock, P - first);
      const Eigen::MatrixXd& E = radial ? *odd_ : *even_;
      stacked.segment(2 * n + (radial ? P : 0) + first, count).noalias() =
          E.middleRows(first, count) * u.segment(radial ? n : 0, n);
    }
#pragma omp for schedule(static)
    for (Eigen::Index b = 0; b < blocks(2 * n, kProductBlock); ++b) {
      const Eigen::Index first = b * kProductBlock, count = std::min(kProductBlock, 2 * n - first);
      out.segment(first, count).noalias() = near_far_.middleRows(first, count) * stacked;
    }
  }
  return out;
}

Eigen::MatrixXd DoubleLayerOperator::dense() const {
  const Eigen::Index n = even_->cols(), P = even_->rows();
  Eigen::MatrixXd A = near_far_.leftCols(2 * n);
  A.leftCols(n) += near_far_.middleCols(2 * n, P) * *even_;
  A.rightCols(n) += near_far_.rightCols(P) * *odd_;
  return A;
}

}  // namespace bendcap::axisym
