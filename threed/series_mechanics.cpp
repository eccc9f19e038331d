#include "threed/series_mechanics.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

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

}  // namespace

Eigen::Matrix3d SeriesMechanics::tensor_at(const Eigen::MatrixXd& M, int row, int column) {
  Eigen::Matrix3d T;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T(r, c) = M(row, column + 3 * r + c);
  return T;
}

int SeriesMechanics::field_columns(Fields fields) {
  switch (fields) {
    case Fields::load: return 0;
    case Fields::traction: return kB;
    case Fields::all: return kTau + 9;
  }
  return 0;
}

SeriesMechanics::SeriesMechanics(const Eigen::MatrixXd& reference, int degree, double kappa_m_reference)
    : harmonics_(degree), curvature_harmonics_(3 * degree / 2, degree), reference_(reference),
      kappa_m_reference_(kappa_m_reference) {
  if (reference.rows() != harmonics_.size() || reference.cols() != 3)
    throw std::invalid_argument("a reference series of degree " + std::to_string(degree) + " has " +
                                std::to_string(harmonics_.size()) + " x 3 coefficients (got " +
                                std::to_string(reference.rows()) + " x " + std::to_string(reference.cols()) + ")");
  const Eigen::MatrixXd X_t = harmonics_.synthesize(reference, Derivative::theta),
                        X_p = harmonics_.synthesize(reference, Derivative::phi);
  const int Q = harmonics_.grid_size();
  reference_inverse_metric_.resize(Q, 3);
  reference_area_.resize(Q);
  for (int q = 0; q < Q; ++q) {
    const Metric G = metric(row3(X_t, q), row3(X_p, q));
    reference_inverse_metric_.row(q) << G.inv_tt, G.inv_tp, G.inv_pp;
    reference_area_(q) = std::sqrt(G.det);
  }
}

SeriesMechanics SeriesMechanics::truncated(int degree) const {
  if (degree < 1 || degree > this->degree())
    throw std::invalid_argument("a series of degree " + std::to_string(this->degree()) + " cannot be truncated to degree " +
                                std::to_string(degree));
  return {reference_.topRows((degree + 1) * (degree + 1)), degree, kappa_m_reference_};
}

Eigen::MatrixXd SeriesMechanics::series(const Eigen::MatrixXd& a, const MembraneLaw& membrane, const BendingLaw& bending,
                                        Fields wanted) const {
  const SphericalHarmonics& sh = harmonics_;
  const int Q = sh.grid_size();
  const Eigen::MatrixXd x_t = sh.synthesize(a, Derivative::theta), x_p = sh.synthesize(a, Derivative::phi);
  const Eigen::MatrixXd x_tt = sh.synthesize(a, Derivative::theta_theta), x_tp = sh.synthesize(a, Derivative::theta_phi),
                        x_pp = sh.synthesize(a, Derivative::phi_phi);

  Eigen::MatrixXd fields(Q, field_columns(Fields::all));  // the grid fields, columns as kNormal ... kTau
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
    const Eigen::Matrix3d tau = tensor_at(fields, q, kTau);
    const Eigen::Vector3d n = fields.block<1, 3>(q, kNormal).transpose();
    const double h = fields(q, kArea);
    const Eigen::Vector3d up_t = row3(dual_t, q), up_p = row3(dual_p, q);
    W_t.row(q) = h * (tau.transpose() * up_t + shear.dot(up_t) * n).transpose();
    W_p.row(q) = h * (tau.transpose() * up_p + shear.dot(up_p) * n).transpose();
  }
  const int c = field_columns(wanted);
  Eigen::MatrixXd out(sh.size(), c + 3);
  if (c > 0) out.leftCols(c) = sh.analyze(fields.leftCols(c), Derivative::value);
  out.rightCols(3) = sh.analyze(W_t, Derivative::theta) + sh.analyze(W_p, Derivative::phi);
  return out;
}

}  // namespace bendcap::threed
