#include "threed/spectral_mechanics.hpp"

#include <algorithm>
#include <cmath>

namespace bendcap::threed {

int SpectralMechanics::default_degree(int node_count) {
  return std::max(1, static_cast<int>(std::floor(std::sqrt(node_count / 2.0))) - 1);
}

SpectralMechanics::SpectralMechanics(const Eigen::Matrix3Xd& material, const Eigen::Matrix3Xd& reference, int degree,
                                     double kappa_m_reference)
    : basis_(SphericalHarmonics(degree), material),
      series_(basis_.fit(reference.transpose()), degree, kappa_m_reference) {}

Eigen::MatrixXd SpectralMechanics::fit(const Eigen::Matrix3Xd& nodes) const { return basis_.fit(nodes.transpose()); }

Eigen::MatrixXd SpectralMechanics::at_nodes(const Eigen::MatrixXd& coefficients) const {
  return basis_.times(coefficients);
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
