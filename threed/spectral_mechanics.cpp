#include "threed/spectral_mechanics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/interrupt.hpp"

namespace bendcap::threed {
namespace {

// basis^T X [size x k] for the basis [n x size] at the nodes and node fields X [n x k], k small.
// Each coefficient's basis column is read once and dotted with every column of X: the whole
// product streams the basis once, where a general matrix product would first copy it into packed
// blocks (for k <= 25 that copy costs as much as the product). Thread-count independent.
Eigen::MatrixXd basis_transpose_times(const Eigen::MatrixXd& basis, const Eigen::MatrixXd& X) {
  const Eigen::Index size = basis.cols(), k = X.cols();
  Eigen::MatrixXd out(size, k);
#pragma omp parallel for schedule(static)
  for (Eigen::Index j = 0; j < size; ++j)
    for (Eigen::Index c = 0; c < k; ++c) out(j, c) = basis.col(j).dot(X.col(c));
  return out;
}

// basis C [n x k] for series coefficients C [size x k], k small: Eigen's matrix product on fixed
// blocks of kRows nodes, one block a task. It packs the basis first, and multiplies the packed
// panels from cache: faster than a loop that streams the basis into blocks of the result, and it
// scales with the threads (docs/performance.md). The blocks are fixed, so the sums are the same
// on any thread count.
Eigen::MatrixXd basis_times(const Eigen::MatrixXd& basis, const Eigen::MatrixXd& C) {
  constexpr Eigen::Index kRows = 512;
  const Eigen::Index n = basis.rows();
  Eigen::MatrixXd out(n, C.cols());
#pragma omp parallel for schedule(dynamic)
  for (Eigen::Index first = 0; first < n; first += kRows) {
    const Eigen::Index rows = std::min(kRows, n - first);
    out.middleRows(first, rows).noalias() = basis.middleRows(first, rows) * C;
  }
  return out;
}

// Y_k of degree <= `degree` at the material labels [3 x n]: [n x size], refused when the series has
// more coefficients than there are nodes.
Eigen::MatrixXd material_basis(const Eigen::Matrix3Xd& material, int degree) {
  const SphericalHarmonics harmonics(degree);
  if (harmonics.size() > material.cols())
    throw std::invalid_argument("the spherical-harmonic degree " + std::to_string(degree) + " needs " +
                                std::to_string(harmonics.size()) + " coefficients, more than the " +
                                std::to_string(material.cols()) + " nodes");
  return harmonics.basis_at(material);
}

// The Cholesky factor of basis^T basis, the least-squares normal equations.
Eigen::LLT<Eigen::MatrixXd> gram_factor(const Eigen::MatrixXd& basis, int degree) {
  // The lower half only (what LLT reads): half the work of a product. In blocks of nodes, with a
  // safe point between them: at level 5 this is most of the setup.
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(basis.cols(), basis.cols());
  constexpr Eigen::Index kBlock = 512;
  for (Eigen::Index first = 0; first < basis.rows(); first += kBlock) {
    stop_if_interrupted();
    const Eigen::Index rows = std::min(kBlock, basis.rows() - first);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(basis.middleRows(first, rows).transpose());
  }
  stop_if_interrupted();
  Eigen::LLT<Eigen::MatrixXd> factor(gram);
  if (factor.info() != Eigen::Success)
    throw std::invalid_argument("the nodes do not determine a spherical-harmonic series of degree " + std::to_string(degree));
  return factor;
}

// The least-squares coefficients [size x 3] of the series through the nodes [3 x n].
Eigen::MatrixXd least_squares(const Eigen::MatrixXd& basis, const Eigen::LLT<Eigen::MatrixXd>& gram,
                              const Eigen::Matrix3Xd& nodes) {
  Eigen::MatrixXd coefficients = basis_transpose_times(basis, nodes.transpose());
  // The triangular solves of the three coordinates are independent and serial each: one a task,
  // the same sums on any thread count.
#pragma omp parallel for schedule(static)
  for (Eigen::Index c = 0; c < coefficients.cols(); ++c) {
    auto column = coefficients.col(c);
    gram.solveInPlace(column);
  }
  return coefficients;
}

}  // namespace

int SpectralMechanics::default_degree(int node_count) {
  return std::max(1, static_cast<int>(std::floor(std::sqrt(node_count / 2.0))) - 1);
}

SpectralMechanics::SpectralMechanics(const Eigen::Matrix3Xd& material, const Eigen::Matrix3Xd& reference, int degree,
                                     double kappa_m_reference)
    : basis_(material_basis(material, degree)),
      gram_(gram_factor(basis_, degree)),
      series_(least_squares(basis_, gram_, reference), degree, kappa_m_reference) {}

Eigen::MatrixXd SpectralMechanics::fit(const Eigen::Matrix3Xd& nodes) const { return least_squares(basis_, gram_, nodes); }

Eigen::MatrixXd SpectralMechanics::at_nodes(const Eigen::MatrixXd& coefficients) const {
  return basis_times(basis_, coefficients);
}

MembraneLoads SpectralMechanics::loads(const Eigen::Matrix3Xd& nodes, const MembraneLaw& membrane,
                                       const BendingLaw& bending, Fields wanted) const {
  using S = SeriesMechanics;
  const S::Fields fields = wanted == Fields::all ? S::Fields::all : S::Fields::traction;
  const int projected = S::field_columns(fields);
  // Everything at the nodes, in one pass over the basis: the series of the grid fields (columns
  // 0 .. projected - 1) and of Delta f h (the last three), evaluated there.
  const Eigen::MatrixXd values = at_nodes(series_.series(fit(nodes), membrane, bending, fields));
  const int n = static_cast<int>(nodes.cols());
  MembraneLoads L;
  L.normals.resize(3, n), L.df.resize(3, n);
  for (int i = 0; i < n; ++i) {
    L.normals.col(i) = values.block<1, 3>(i, S::kNormal).transpose().normalized();
    L.df.col(i) = values.block<1, 3>(i, projected).transpose() / values(i, S::kArea);
  }
  if (wanted == Fields::traction) return L;
  L.q.resize(3, n), L.principal_tensions.resize(2, n);
  L.B.resize(n), L.m.resize(n), L.tau.resize(n), L.kappa_m.resize(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d normal = L.normals.col(i);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - normal * normal.transpose();
    const Eigen::Matrix3d B = P * S::tensor_at(values, i, S::kB) * P;
    L.B[i] = 0.5 * (B + B.transpose());
    L.kappa_m(i) = 0.5 * L.B[i].trace();
    L.m[i] = bending.moment_tensor(L.B[i], P, series_.kappa_m_reference());
    L.q.col(i) = P * values.block<1, 3>(i, S::kQ).transpose();
    L.tau[i] = S::tensor_at(values, i, S::kTau);
    L.principal_tensions.col(i) = principal_tensions(L.tau[i], normal);
  }
  return L;
}

}  // namespace bendcap::threed
