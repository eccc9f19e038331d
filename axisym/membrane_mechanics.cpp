#include "axisym/membrane_mechanics.hpp"

namespace bendcap::axisym {
namespace {

// g / sigma at the markers for an odd function g (vanishing at the poles), with the pole limit
// g_theta / sigma_theta.
Eigen::VectorXd over_sigma(const Eigen::VectorXd& g, const Eigen::VectorXd& g_t, const MeridianGeometry& geo) {
  const Eigen::Index last = g.size() - 1;
  Eigen::VectorXd out = g.cwiseQuotient(geo.sigma);
  out(0) = g_t(0) / geo.sigma_t(0);
  out(last) = g_t(last) / geo.sigma_t(last);
  return out;
}

// The hoop term (sigma_s / sigma) d at the markers for an even difference d of principal
// quantities (m_s - m_phi, tau_s - tau_phi), which vanishes at the poles to second order in s:
// there the term's limit is zero.
Eigen::VectorXd hoop_term(const Eigen::VectorXd& sigma_s, const Eigen::VectorXd& d, const MeridianGeometry& geo) {
  Eigen::VectorXd out = sigma_s.cwiseProduct(d).cwiseQuotient(geo.sigma);
  out(0) = out(out.size() - 1) = 0.0;
  return out;
}

}  // namespace

NodeOperators::NodeOperators(const MeridianBasis& basis)
    : even_d1(basis.node_derivative(Parity::even, 1)),
      even_d2(basis.node_derivative(Parity::even, 2)),
      odd_d1(basis.node_derivative(Parity::odd, 1)),
      odd_d2(basis.node_derivative(Parity::odd, 2)) {}

MeridianGeometry meridian_geometry(const NodeOperators& ops, const Eigen::VectorXd& x, const Eigen::VectorXd& sigma) {
  MeridianGeometry g;
  g.x = x;
  g.sigma = sigma;
  g.x_t = ops.even_d1 * x;
  g.sigma_t = ops.odd_d1 * sigma;
  const Eigen::VectorXd x_tt = ops.even_d2 * x;
  const Eigen::VectorXd sigma_tt = ops.odd_d2 * sigma;
  g.s_t = (g.x_t.array().square() + g.sigma_t.array().square()).sqrt();
  // kappa_s = (x_tt sigma_t - sigma_tt x_t) / s_t^3 (curvature of a plane curve in any parameter).
  g.kappa_s = (x_tt.cwiseProduct(g.sigma_t) - sigma_tt.cwiseProduct(g.x_t)).cwiseQuotient(g.s_t.cwiseProduct(g.s_t).cwiseProduct(g.s_t));
  // kappa_phi = x_s / sigma; at the poles it equals kappa_s (the surface is locally spherical).
  g.kappa_phi = g.x_t.cwiseQuotient(g.s_t.cwiseProduct(g.sigma));
  const Eigen::Index last = x.size() - 1;
  g.kappa_phi(0) = g.kappa_s(0);
  g.kappa_phi(last) = g.kappa_s(last);
  return g;
}

MembraneLoads membrane_loads(const NodeOperators& ops, const MeridianGeometry& g, const MembraneReference& ref,
                             const MembraneLaw& membrane, const BendingLaw& bending) {
  const Eigen::Index n = g.x.size();
  const Eigen::Index last = n - 1;
  MembraneLoads L;
  // Principal stretches: lambda_s = ds/ds^R, lambda_phi = sigma/sigma^R (-> sigma_t/sigma^R_t at a pole).
  L.lambda_s = g.s_t.cwiseQuotient(ref.s_t);
  L.lambda_phi = g.sigma.cwiseQuotient(ref.sigma);
  L.lambda_phi(0) = g.sigma_t(0) / ref.sigma_t(0);
  L.lambda_phi(last) = g.sigma_t(last) / ref.sigma_t(last);

  L.tau_s.resize(n), L.tau_phi.resize(n), L.m_s.resize(n), L.m_phi.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto tau = membrane.principal_tensions(L.lambda_s(j), L.lambda_phi(j));
    L.tau_s(j) = tau[0];
    L.tau_phi(j) = tau[1];
    const auto m = bending.principal_moments(g.kappa_s(j), g.kappa_phi(j), L.lambda_s(j), L.lambda_phi(j),
                                             ref.kappa_s(j), ref.kappa_phi(j));
    L.m_s(j) = m[0];
    L.m_phi(j) = m[1];
  }

  // Hoop factor sigma_s / sigma = sigma_t / (s_t sigma), applied to odd differences g with limits.
  const Eigen::VectorXd inv_s_t = g.s_t.cwiseInverse();
  const Eigen::VectorXd sigma_s = g.sigma_t.cwiseProduct(inv_s_t);

  // q = dm_s/ds + (sigma_s / sigma)(m_s - m_phi)   (eq. 3.15 with d/dsigma = (1/sigma_s) d/ds).
  L.q = (ops.even_d1 * L.m_s).cwiseProduct(inv_s_t) + hoop_term(sigma_s, L.m_s - L.m_phi, g);
  L.q(0) = L.q(last) = 0.0;

  // Normal traction jump: kappa_s tau_s + kappa_phi tau_phi - (1/sigma) d(sigma q)/ds, with
  // (1/sigma) d(sigma q)/ds = q_s + sigma_s q / sigma  (-> 2 q_s at a pole).
  const Eigen::VectorXd q_t = ops.odd_d1 * L.q;
  const Eigen::VectorXd q_over_sigma = over_sigma(L.q, q_t, g);
  const Eigen::VectorXd div_q = q_t.cwiseProduct(inv_s_t) + sigma_s.cwiseProduct(q_over_sigma);
  L.df_n = g.kappa_s.cwiseProduct(L.tau_s) + g.kappa_phi.cwiseProduct(L.tau_phi) - div_q;

  // Tangential traction jump: -[dtau_s/ds + (sigma_s/sigma)(tau_s - tau_phi) + kappa_s q].
  L.df_t = -((ops.even_d1 * L.tau_s).cwiseProduct(inv_s_t) + hoop_term(sigma_s, L.tau_s - L.tau_phi, g) +
              g.kappa_s.cwiseProduct(L.q));
  L.df_t(0) = L.df_t(last) = 0.0;

  // Delta f = df_n n + df_t t_s with t_s = (x_s, sigma_s), n = (-sigma_s, x_s).
  const Eigen::VectorXd x_s = g.x_t.cwiseProduct(inv_s_t);
  L.df_x = -L.df_n.cwiseProduct(sigma_s) + L.df_t.cwiseProduct(x_s);
  L.df_sigma = L.df_n.cwiseProduct(x_s) + L.df_t.cwiseProduct(sigma_s);
  L.df_sigma(0) = L.df_sigma(last) = 0.0;
  return L;
}

}  // namespace bendcap::axisym
