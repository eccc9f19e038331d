#include "threed/octant_basis.hpp"

#include <bit>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>

#include "common/interrupt.hpp"

namespace bendcap::threed {
namespace {

/// chi_p(sigma) = (-1)^popcount(p & sigma).
double character(int p, int sigma) { return (std::popcount(static_cast<unsigned>(p & sigma)) & 1) ? -1.0 : 1.0; }

}  // namespace

int OctantBasis::parity_class(int l, int m) {
  const int a = std::abs(m);
  const bool sine = m < 0;
  return ((a % 2 == 1) != sine ? 1 : 0) | (sine ? 2 : 0) | ((l + a) % 2 == 1 ? 4 : 0);
}

OctantBasis::OctantBasis(const SphericalHarmonics& harmonics, const Eigen::Matrix3Xd& labels)
    : orbit_(labels.cols()), sign_(labels.cols()) {
  const int n = static_cast<int>(labels.cols()), L = harmonics.degree();
  if (harmonics.size() > n)
    throw std::invalid_argument("the spherical-harmonic degree " + std::to_string(L) + " needs " +
                                std::to_string(harmonics.size()) + " coefficients, more than the " + std::to_string(n) +
                                " nodes");
  const std::invalid_argument not_symmetric(
      "the material labels are not mapped onto themselves by the reflections x, y, z -> -x, -y, -z");
  // The orbits: nodes with the same |coordinates|, bit for bit; each node's sign pattern.
  std::map<std::array<double, 3>, int> orbit_of;
  std::vector<int> members, zero_mask;
  std::vector<std::array<double, 3>> first_octant;  // s_r of each orbit
  for (int i = 0; i < n; ++i) {
    std::array<double, 3> key;
    int sigma = 0, zeros = 0;
    for (int a = 0; a < 3; ++a) {
      key[a] = std::abs(labels(a, i));
      if (labels(a, i) < 0.0) sigma |= 1 << a;
      if (labels(a, i) == 0.0) zeros |= 1 << a;
    }
    const auto [it, added] = orbit_of.emplace(key, static_cast<int>(members.size()));
    if (added) members.push_back(0), zero_mask.push_back(zeros), first_octant.push_back(key);
    orbit_[i] = it->second, sign_[i] = static_cast<unsigned char>(sigma);
    ++members[it->second];
  }
  // An orbit holds one node per distinct image: 2^(nonzero coordinates) of them. (Two nodes of an
  // orbit with one sign pattern would be one point twice; fewer nodes, a missing image.)
  std::vector<int> seen(members.size(), 0);
  for (int i = 0; i < n; ++i) {
    int& patterns = seen[orbit_[i]];
    if (patterns & (1 << sign_[i])) throw not_symmetric;
    patterns |= 1 << sign_[i];
  }
  for (size_t r = 0; r < members.size(); ++r)
    if (members[r] != 1 << (3 - std::popcount(static_cast<unsigned>(zero_mask[r])))) throw not_symmetric;

  // The basis at the representatives, columns grouped by class; zero where a reflection that fixes
  // the orbit makes the class vanish.
  for (int p = 0; p < 8; ++p) {
    class_begin_[p] = static_cast<int>(class_order_.size());
    for (int l = 0; l <= L; ++l)
      for (int m = -l; m <= l; ++m)
        if (parity_class(l, m) == p) class_order_.push_back(SphericalHarmonics::index(l, m));
  }
  class_begin_[8] = static_cast<int>(class_order_.size());
  const int R = static_cast<int>(first_octant.size());
  Eigen::Matrix3Xd representatives(3, R);
  for (int r = 0; r < R; ++r)
    representatives.col(r) = Eigen::Vector3d(first_octant[r][0], first_octant[r][1], first_octant[r][2]);
  const Eigen::MatrixXd at_representatives = harmonics.basis_at(representatives);
  reduced_.resize(R, size());
  for (int p = 0; p < 8; ++p)
    for (int j = class_begin_[p]; j < class_begin_[p + 1]; ++j)
      for (int r = 0; r < R; ++r) reduced_(r, j) = (p & zero_mask[r]) ? 0.0 : at_representatives(r, class_order_[j]);

  const Eigen::VectorXd orbit_size = Eigen::Map<const Eigen::VectorXi>(members.data(), R).cast<double>();
  for (int p = 0; p < 8; ++p) {
    stop_if_interrupted();
    const auto R_p = reduced_.middleCols(class_begin_[p], class_begin_[p + 1] - class_begin_[p]);
    gram_[p].compute(R_p.transpose() * orbit_size.asDiagonal() * R_p);
    if (gram_[p].info() != Eigen::Success)
      throw std::invalid_argument("the nodes do not determine a spherical-harmonic series of degree " +
                                  std::to_string(L));
  }
}

Eigen::MatrixXd OctantBasis::orbit_sums(const Eigen::MatrixXd& X, int p) const {
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(orbit_count(), X.cols());
  for (int i = 0; i < node_count(); ++i) Z.row(orbit_[i]) += character(p, sign_[i]) * X.row(i);
  return Z;
}

Eigen::MatrixXd OctantBasis::reduced_transpose_times(const Eigen::MatrixXd& X) const {
  Eigen::MatrixXd out(size(), X.cols());
  // One class a task: the same sums on any thread count.
#pragma omp parallel for schedule(dynamic)
  for (int p = 0; p < 8; ++p) {
    const int first = class_begin_[p], count = class_begin_[p + 1] - first;
    out.middleRows(first, count).noalias() = reduced_.middleCols(first, count).transpose() * orbit_sums(X, p);
  }
  return out;
}

Eigen::MatrixXd OctantBasis::in_harmonic_order(const Eigen::MatrixXd& by_class) const {
  Eigen::MatrixXd out(size(), by_class.cols());
  for (int j = 0; j < size(); ++j) out.row(class_order_[j]) = by_class.row(j);
  return out;
}

Eigen::MatrixXd OctantBasis::fit(const Eigen::MatrixXd& X) const {
  Eigen::MatrixXd by_class = reduced_transpose_times(X);
  for (int p = 0; p < 8; ++p) {
    auto block = by_class.middleRows(class_begin_[p], class_begin_[p + 1] - class_begin_[p]);
    gram_[p].solveInPlace(block);
  }
  return in_harmonic_order(by_class);
}

Eigen::MatrixXd OctantBasis::times(const Eigen::MatrixXd& C) const {
  const int k = static_cast<int>(C.cols());
  // V = [V_0 ... V_7], V_p = R_p C_p [orbits x k]: one class a task.
  Eigen::MatrixXd V(orbit_count(), 8 * k);
#pragma omp parallel for schedule(dynamic)
  for (int p = 0; p < 8; ++p) {
    const int first = class_begin_[p], count = class_begin_[p + 1] - first;
    Eigen::MatrixXd C_p(count, k);
    for (int j = 0; j < count; ++j) C_p.row(j) = C.row(class_order_[first + j]);
    V.middleCols(p * k, k).noalias() = reduced_.middleCols(first, count) * C_p;
  }
  Eigen::MatrixXd out(node_count(), k);
  for (int i = 0; i < node_count(); ++i) {
    auto row = out.row(i);
    row = V.block(orbit_[i], 0, 1, k);
    for (int p = 1; p < 8; ++p) row += character(p, sign_[i]) * V.block(orbit_[i], p * k, 1, k);
  }
  return out;
}

}  // namespace bendcap::threed
