#include "threed/stokes_sums.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/stokes_green.hpp"

namespace bendcap::threed {
namespace {

// The blocked and tiled sums reorder the same floating-point additions: they agree with the plain
// sum to rounding (sums of ~100 terms of size ~1).
constexpr double kReorderTol = 1e-12;

struct RandomPoints {
  QuadraturePoints points;
  PointField field;
};

/// n points in the box [-1, 1]^3 shifted by 3 along z (away from the targets near the origin), unit
/// normals, weights and field values in [-1, 1].
RandomPoints random_points(int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  RandomPoints r;
  r.field.resize(n);
  for (int q = 0; q < n; ++q) {
    const Eigen::Vector3d x(uniform(random), uniform(random), 3.0 + uniform(random));
    const Eigen::Vector3d normal = Eigen::Vector3d(uniform(random), uniform(random), uniform(random)).normalized();
    r.points.push_back(x, normal, uniform(random));
    r.field.x[q] = uniform(random), r.field.y[q] = uniform(random), r.field.z[q] = uniform(random);
  }
  return r;
}

template <KernelKind kind>
void expect_blocks_equal_the_plain_sum() {
  constexpr int kWidth = 8, kBlocks = 5;
  const RandomPoints r = random_points(kWidth * 9, 3);
  const std::vector<int> first = {40, 0, 64, 16, 8};  // blocks in any order
  const Eigen::Vector3d x0(0.1, -0.2, 0.3), u0(0.5, 0.25, -1.0);
  Eigen::Vector3d plain = Eigen::Vector3d::Zero();
  for (int b = 0; b < kBlocks; ++b) plain += sum_over_points<kind>(r.points, r.field, first[b], first[b] + kWidth, x0, u0);
  const Eigen::Vector3d blocked = sum_over_blocks<kind, kWidth>(r.points, r.field, first.data(), kBlocks, x0, u0);
  EXPECT_LT((blocked - plain).norm(), kReorderTol * plain.norm());
}

// The vectorised loops are the kernels of common/stokes_green.hpp, the normalisation of eq. (2.2):
// sum_q w_q G(x_q - x0) f_q and sum_q w_q K(x_q - x0, n_q) (u_q - u0), summed here matrix by matrix.
TEST(StokesSums, PlainSumsAreTheKernelsOfTheGreensFunctions) {
  const RandomPoints r = random_points(37, 11);
  const Eigen::Vector3d x0(0.1, -0.2, 0.3), u0(0.5, 0.25, -1.0);
  Eigen::Vector3d single = Eigen::Vector3d::Zero(), dipole = Eigen::Vector3d::Zero();
  for (int q = 0; q < 37; ++q) {
    const Eigen::Vector3d d = Eigen::Vector3d(r.points.x[q], r.points.y[q], r.points.z[q]) - x0;
    const Eigen::Vector3d n(r.points.nx[q], r.points.ny[q], r.points.nz[q]);
    const Eigen::Vector3d f(r.field.x[q], r.field.y[q], r.field.z[q]);
    single += r.points.w[q] * stokeslet(d) * f;
    dipole += r.points.w[q] * stresslet_dot_normal(d, n) * (f - u0);
  }
  const Eigen::Vector3d S = sum_over_points<KernelKind::stokeslet>(r.points, r.field, 0, 37, x0, Eigen::Vector3d::Zero());
  const Eigen::Vector3d D = sum_over_points<KernelKind::stresslet>(r.points, r.field, 0, 37, x0, u0);
  EXPECT_LT((S - single).norm(), kReorderTol * single.norm());
  EXPECT_LT((D - dipole).norm(), kReorderTol * dipole.norm());
}

TEST(StokesSums, BlockedSumEqualsThePlainSumForBothKernels) {
  expect_blocks_equal_the_plain_sum<KernelKind::stokeslet>();
  expect_blocks_equal_the_plain_sum<KernelKind::stresslet>();
}

template <KernelKind kind>
void expect_tiled_targets_equal_the_plain_sums(int targets) {
  const RandomPoints r = random_points(29, 5);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  TargetBlock block;
  block.resize(targets);
  std::vector<Eigen::Vector3d> x0(targets), u0(targets);
  for (int k = 0; k < targets; ++k) {
    x0[k] = Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
    u0[k] = Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
    block.set(k, x0[k], u0[k]);
  }
  sum_to_targets<kind>(r.points, r.field, 3, 29, block);
  for (int k = 0; k < targets; ++k) {
    const Eigen::Vector3d plain = sum_over_points<kind>(r.points, r.field, 3, 29, x0[k], u0[k]);
    EXPECT_LT((block.sum(k) - plain).norm(), kReorderTol * plain.norm()) << targets << " targets, target " << k;
  }
}

TEST(StokesSums, TiledTargetSumsEqualThePlainSumsForAnyTargetCount) {
  for (int targets : {1, 8, 11, 19}) {  // a part lane, whole lanes, and both
    expect_tiled_targets_equal_the_plain_sums<KernelKind::stokeslet>(targets);
    expect_tiled_targets_equal_the_plain_sums<KernelKind::stresslet>(targets);
  }
}

}  // namespace
}  // namespace bendcap::threed
