#include "threed/spectral_mechanics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/interrupt.hpp"

namespace bendcap::threed {
namespace {

using Derivative = SphericalHarmonics::Derivative;

// The metric of the surface at a grid point from its tangents x_theta, x_phi.
struct Metric {
  double tt, tp, pp;     // g_ab
  double det;            // det g
  double inv_tt, inv_tp, inv_pp;  // g^ab
};

Metric metric(const Eigen::Vector3d& x_t, const Eigen::Vector3d& x_p) {
  Metric g{x_t.dot(x_t), x_t.dot(x_p), x_p.dot(x_p), 0.0, 0.0, 0.0, 0.0};
  g.det = g.tt * g.pp - g.tp * g.tp;
  g.inv_tt = g.pp / g.det, g.inv_tp = -g.tp / g.det, g.inv_pp = g.tt / g.det;
  return g;
}

Eigen::Vector3d row3(const Eigen::MatrixXd& M, int q) { return M.row(q).transpose(); }

// A 3 x 3 tensor stored row-major in 9 consecutive columns of row q.
void store(Eigen::MatrixXd& M, int q, int column, const Eigen::Matrix3d& T) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(q, column + 3 * i + j) = T(i, j);
}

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

Eigen::Matrix3d load(const Eigen::MatrixXd& M, int i, int column) {
  Eigen::Matrix3d T;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T(r, c) = M(i, column + 3 * r + c);
  return T;
}

}  // namespace

int SpectralMechanics::default_degree(int node_count) {
  return std::max(1, static_cast<int>(std::floor(std::sqrt(node_count / 2.0))) - 1);
}

SpectralMechanics::SpectralMechanics(const Eigen::Matrix3Xd& material, const Eigen::Matrix3Xd& reference, int degree,
                                     double kappa_m_reference)
    : harmonics_(degree),
      curvature_harmonics_(3 * degree / 2, degree),
      basis_(harmonics_.basis_at(material)), kappa_m_reference_(kappa_m_reference) {
  if (harmonics_.size() > material.cols())
    throw std::invalid_argument("the spherical-harmonic degree " + std::to_string(degree) + " needs " +
                                std::to_string(harmonics_.size()) + " coefficients, more than the " +
                                std::to_string(material.cols()) + " nodes");
  // The Gram matrix basis^T basis, its lower half only (what LLT reads): half the work of a product.
  // In blocks of nodes, with a safe point between them: at level 5 this is most of the setup.
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(harmonics_.size(), harmonics_.size());
  constexpr Eigen::Index kBlock = 512;
  for (Eigen::Index first = 0; first < basis_.rows(); first += kBlock) {
    stop_if_interrupted();
    const Eigen::Index rows = std::min(kBlock, basis_.rows() - first);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(basis_.middleRows(first, rows).transpose());
  }
  stop_if_interrupted();
  gram_.compute(gram);
  if (gram_.info() != Eigen::Success)
    throw std::invalid_argument("the nodes do not determine a spherical-harmonic series of degree " + std::to_string(degree));
  const Eigen::MatrixXd A = fit(reference);
  const Eigen::MatrixXd X_t = harmonics_.synthesize(A, Derivative::theta), X_p = harmonics_.synthesize(A, Derivative::phi);
  const int Q = harmonics_.grid_size();
  reference_inverse_metric_.resize(Q, 3);
  reference_area_.resize(Q);
  for (int q = 0; q < Q; ++q) {
    const Metric G = metric(row3(X_t, q), row3(X_p, q));
    reference_inverse_metric_.row(q) << G.inv_tt, G.inv_tp, G.inv_pp;
    reference_area_(q) = std::sqrt(G.det);
  }
}

Eigen::MatrixXd SpectralMechanics::fit(const Eigen::Matrix3Xd& nodes) const {
  Eigen::MatrixXd coefficients = basis_transpose_times(basis_, nodes.transpose());
  // The triangular solves of the three coordinates are independent and serial each: one a task,
  // the same sums on any thread count.
#pragma omp parallel for schedule(static)
  for (Eigen::Index c = 0; c < coefficients.cols(); ++c) {
    auto column = coefficients.col(c);
    gram_.solveInPlace(column);
  }
  return coefficients;
}

MembraneLoads SpectralMechanics::loads(const Eigen::Matrix3Xd& nodes, const MembraneLaw& membrane,
                                       const BendingLaw& bending, Fields wanted) const {
  const SphericalHarmonics& sh = harmonics_;
  const int Q = sh.grid_size();
  const Eigen::MatrixXd a = fit(nodes);
  const Eigen::MatrixXd x_t = sh.synthesize(a, Derivative::theta), x_p = sh.synthesize(a, Derivative::phi);
  const Eigen::MatrixXd x_tt = sh.synthesize(a, Derivative::theta_theta), x_tp = sh.synthesize(a, Derivative::theta_phi),
                        x_pp = sh.synthesize(a, Derivative::phi_phi);

  // Columns of the grid fields that go to the nodes: n (0-2), h = dA/dOmega (3), then with
  // Fields::all B (4-12), q (13-15), tau (16-24).
  constexpr int kNormal = 0, kArea = 3, kB = 4, kQ = 13, kTau = 16, kFields = 25;
  const int projected = wanted == Fields::all ? kFields : kB;
  Eigen::MatrixXd fields(Q, kFields);
  Eigen::MatrixXd dual_t(Q, 3), dual_p(Q, 3);  // x^theta, x^phi
  Eigen::MatrixXd twice_kappa(Q, 1);
#pragma omp parallel for schedule(static)
  for (int q = 0; q < Q; ++q) {
    const Eigen::Vector3d t = row3(x_t, q), p = row3(x_p, q);
    const Metric g = metric(t, p);
    const double sqrt_g = std::sqrt(g.det);
    const Eigen::Vector3d n = t.cross(p) / sqrt_g;
    const Eigen::Vector3d up_t = g.inv_tt * t + g.inv_tp * p, up_p = g.inv_tp * t + g.inv_pp * p;
    // Second fundamental form b_ab = x_ab . n, and B = grad_s n = -b_ab x^a x^b (3.7).
    const double b_tt = row3(x_tt, q).dot(n), b_tp = row3(x_tp, q).dot(n), b_pp = row3(x_pp, q).dot(n);
    const Eigen::Matrix3d B = -(b_tt * up_t * up_t.transpose() + b_tp * (up_t * up_p.transpose() + up_p * up_t.transpose()) +
                                b_pp * up_p * up_p.transpose());
    twice_kappa(q, 0) = B.trace();  // (3.6)
    // V^2 = F^S F^S^T = G^ab x_a x_b (4.1)-(4.2); J = lambda_1 lambda_2, I1 = tr V^2.
    const double Gtt = reference_inverse_metric_(q, 0), Gtp = reference_inverse_metric_(q, 1),
                 Gpp = reference_inverse_metric_(q, 2);
    const Eigen::Matrix3d V2 = Gtt * t * t.transpose() + Gtp * (t * p.transpose() + p * t.transpose()) + Gpp * p * p.transpose();
    const double J = sqrt_g / reference_area_(q);
    const TensionCoefficients c = membrane.coefficients(J, V2.trace());
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - n * n.transpose();
    fields.block<1, 3>(q, kNormal) = n.transpose();
    store(fields, q, kB, B);
    store(fields, q, kTau, c.a * P + c.b * V2);  // (4.3)
    // dA / dOmega: sqrt(g) dtheta dphi over sin(theta) dtheta dphi.
    fields(q, kArea) = sqrt_g / std::sin(sh.theta(q));
    dual_t.row(q) = up_t.transpose(), dual_p.row(q) = up_p.transpose();
  }

  // q = kappa_B grad_s(2 kappa_m) = kappa_B (x^theta d_theta + x^phi d_phi)(2 kappa_m).
  const Eigen::MatrixXd kappa_series = curvature_harmonics_.analyze(twice_kappa, Derivative::value);
  const Eigen::MatrixXd k_t = curvature_harmonics_.synthesize(kappa_series, Derivative::theta),
                        k_p = curvature_harmonics_.synthesize(kappa_series, Derivative::phi);
  // The Galerkin weights of (3.9): T = tau + q n, W_a = h T^T x^a, against d_a Y_k.
  Eigen::MatrixXd W_t(Q, 3), W_p(Q, 3);
#pragma omp parallel for schedule(static)
  for (int q = 0; q < Q; ++q) {
    const Eigen::Vector3d shear = bending.modulus * (k_t(q, 0) * row3(dual_t, q) + k_p(q, 0) * row3(dual_p, q));
    fields.block<1, 3>(q, kQ) = shear.transpose();
    const Eigen::Matrix3d tau = load(fields, q, kTau);
    const Eigen::Vector3d n = fields.block<1, 3>(q, kNormal).transpose();
    const double h = fields(q, kArea);
    const Eigen::Vector3d up_t = row3(dual_t, q), up_p = row3(dual_p, q);
    W_t.row(q) = h * (tau.transpose() * up_t + shear.dot(up_t) * n).transpose();
    W_p.row(q) = h * (tau.transpose() * up_p + shear.dot(up_p) * n).transpose();
  }
  const Eigen::MatrixXd df_h = sh.analyze(W_t, Derivative::theta) + sh.analyze(W_p, Derivative::phi);

  // Everything at the nodes, in one pass over the basis: the series of the grid fields (columns
  // 0 .. projected - 1) and of Delta f h (the last three), evaluated there.
  Eigen::MatrixXd series(sh.size(), projected + 3);
  series << sh.analyze(fields.leftCols(projected), Derivative::value), df_h;
  const Eigen::MatrixXd at_nodes = basis_times(basis_, series);
  const int n = static_cast<int>(nodes.cols());
  MembraneLoads L;
  L.normals.resize(3, n), L.df.resize(3, n);
  for (int i = 0; i < n; ++i) {
    L.normals.col(i) = at_nodes.block<1, 3>(i, kNormal).transpose().normalized();
    L.df.col(i) = at_nodes.block<1, 3>(i, projected).transpose() / at_nodes(i, kArea);
  }
  if (wanted == Fields::traction) return L;
  L.q.resize(3, n), L.principal_tensions.resize(2, n);
  L.B.resize(n), L.m.resize(n), L.tau.resize(n), L.kappa_m.resize(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d normal = L.normals.col(i);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - normal * normal.transpose();
    const Eigen::Matrix3d B = P * load(at_nodes, i, kB) * P;
    L.B[i] = 0.5 * (B + B.transpose());
    L.kappa_m(i) = 0.5 * L.B[i].trace();
    L.m[i] = bending.moment_tensor(L.B[i], P, kappa_m_reference_);
    L.q.col(i) = P * at_nodes.block<1, 3>(i, kQ).transpose();
    L.tau[i] = load(at_nodes, i, kTau);
    L.principal_tensions.col(i) = principal_tensions(L.tau[i], normal);
  }
  return L;
}

}  // namespace bendcap::threed
