#pragma once
// out += A X for dense matrices, in fixed blocks of rows of A (and out), one block a task of an
// OpenMP loop. Eigen's own parallelism is off (cmake/Warnings.cmake: its hidden regions cost a
// time slice each on a loaded machine), so the products large enough to gain from threads say so
// here. The blocks do not depend on the thread count, and neither do the bits of the result: every
// row is summed by one thread in the same order.

#include <Eigen/Core>
#include <algorithm>

namespace bendcap {

/// out += a * x, `block` rows at a time. `out` may be a block expression (a column range of a
/// larger matrix); it must not alias a or x.
template <class Out, class A, class X>
void add_row_block_product(Out&& out, const A& a, const X& x, Eigen::Index block) {
  const Eigen::Index rows = a.rows(), blocks = (rows + block - 1) / block;
#pragma omp parallel for schedule(static)
  for (Eigen::Index b = 0; b < blocks; ++b) {
    const Eigen::Index first = b * block, count = std::min(block, rows - first);
    out.middleRows(first, count).noalias() += a.middleRows(first, count) * x;
  }
}

}  // namespace bendcap
