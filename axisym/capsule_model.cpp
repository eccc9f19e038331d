#include "axisym/capsule_model.hpp"

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "common/gmres.hpp"
#include "common/imposed_flow.hpp"
#include "common/output.hpp"
#include "common/reference_shapes.hpp"
#include "common/timeseries_columns.hpp"
#include "common/velocity_equation.hpp"

namespace bendcap::axisym {
namespace {

// Largest value of a smooth function of theta near the best of the markers: Brent's minimisation
// (Boost.Math) of -f on the spectral interpolant over the two neighbouring intervals. Brent locates
// the argument to sqrt(eps) (half the double's digits), which puts the value at the smooth
// maximum to rounding.
double refined_maximum(const std::function<double(double)>& f, double theta_best, double h) {
  const double lo = std::max(0.0, theta_best - h), hi = std::min(std::numbers::pi, theta_best + h);
  std::uintmax_t iterations = 100;
  const auto [theta, minus_f] = boost::math::tools::brent_find_minima([&](double t) { return -f(t); }, lo, hi,
                                                                     std::numeric_limits<double>::digits / 2, iterations);
  (void)theta;
  return std::max(-minus_f, f(theta_best));
}

}  // namespace

CapsuleModel::CapsuleModel(const Params& params)
    : params_(params),
      basis_(params.discretization.elements, params.discretization.filter),
      operators_(basis_),
      integral_(basis_, params.discretization.quadrature_points, params.discretization.elliptic_integrals),
      diagnostics_points_(gauss_points(basis_, params.discretization.quadrature_points, 1)),
      membrane_(MembraneLaw::from_params(params.membrane)),
      bending_(BendingLaw::from_params(params.bending)) {
  const ReferenceShape shape(params.shape);
  const int n = basis_.nodes();
  initial_state_.resize(2 * n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d p = shape.meridian(basis_.theta(j));
    initial_state_(j) = p(0);
    initial_state_(n + j) = j == 0 || j == n - 1 ? 0.0 : p(1);
  }
  // The reference of the elastic tensions is the initial shape, as discretised (initial stretches
  // are exactly 1); the reference curvatures follow [bending] reference.
  const MeridianGeometry g = meridian_geometry(operators_, initial_state_.head(n), initial_state_.tail(n));
  reference_.s_t = g.s_t;
  reference_.sigma = g.sigma;
  reference_.sigma_t = g.sigma_t;
  if (params.bending.reference == BendingReference::initial) {
    reference_.kappa_s = g.kappa_s;
    reference_.kappa_phi = g.kappa_phi;
  } else {
    const double kappa = uniform_reference_curvature(params.bending.reference, params.shape.equivalent_radius);
    reference_.kappa_s = Eigen::VectorXd::Constant(n, kappa);
    reference_.kappa_phi = Eigen::VectorXd::Constant(n, kappa);
  }
}

CapsuleEvaluation CapsuleModel::evaluate(const Eigen::VectorXd& state) const {
  const int n = basis_.nodes();
  const Eigen::VectorXd x = state.head(n), sigma = state.tail(n);
  CapsuleEvaluation out;
  out.geometry = meridian_geometry(operators_, x, sigma);
  out.loads = membrane_loads(operators_, out.geometry, reference_, membrane_, bending_);

  const VelocityEquation equation{params_.fluid.viscosity, params_.fluid.viscosity_ratio};
  Eigen::VectorXd u_inf(2 * n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d u = imposed_velocity_axisymmetric(params_.flow, Eigen::Vector2d(x(j), sigma(j)));
    u_inf(j) = u(0);
    u_inf(n + j) = u(1);
  }
  const Eigen::VectorXd S = integral_.single_layer(x, sigma, out.loads.df_x, out.loads.df_sigma);
  if (equation.explicit_velocity()) {
    out.velocity = equation.single_layer_velocity(u_inf, S);  // eq. (2.2), lambda = 1
  } else {
    // Eq. (2.2), (I - c A) u = rhs, by GMRES on the factored A (axisym/double_layer_operator.hpp),
    // from u = rhs. The radial velocity of the poles is zero by symmetry: their rows are the identity.
    const DoubleLayerOperator A = integral_.double_layer(x, sigma);
    const double c = equation.double_layer_factor();
    const auto system = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      Eigen::VectorXd Lv = v - c * A(v);
      for (int pole : {n, 2 * n - 1}) Lv(pole) = v(pole);
      return Lv;
    };
    Eigen::VectorXd rhs = equation.right_hand_side(u_inf, S);
    for (int pole : {n, 2 * n - 1}) rhs(pole) = 0.0;
    out.velocity = rhs;
    last_solve_ = gmres(system, rhs, out.velocity, GmresOptions{.tolerance = kSolveTolerance});
  }
  out.velocity(n) = out.velocity(2 * n - 1) = 0.0;
  return out;
}

ShapeDiagnostics CapsuleModel::diagnostics(const Eigen::VectorXd& state) const {
  const int n = basis_.nodes();
  const Eigen::VectorXd x = state.head(n), sigma = state.tail(n);
  const PointSet& pts = diagnostics_points_;
  const Eigen::VectorXd xq = pts.even * x, sq = pts.odd * sigma;
  const Eigen::VectorXd x_t = pts.even_d1 * x, s_t = pts.odd_d1 * sigma;
  ShapeDiagnostics d;
  for (int p = 0; p < pts.size(); ++p) {
    d.volume += pts.weight[p] * std::numbers::pi * sq(p) * sq(p) * x_t(p);              // pi int sigma^2 dx
    d.area += pts.weight[p] * 2.0 * std::numbers::pi * sq(p) * std::hypot(x_t(p), s_t(p));  // 2 pi int sigma ds
  }
  const Eigen::VectorXd cx = basis_.coefficients(Parity::even, x), cs = basis_.coefficients(Parity::odd, sigma);
  const double h = basis_.theta(1);
  Eigen::Index jmax, jmin, jsig;
  x.maxCoeff(&jmax);
  x.minCoeff(&jmin);
  sigma.maxCoeff(&jsig);
  const double x_max = refined_maximum([&](double t) { return basis_.evaluate(Parity::even, cx, t); }, basis_.theta(int(jmax)), h);
  const double x_min = -refined_maximum([&](double t) { return -basis_.evaluate(Parity::even, cx, t); }, basis_.theta(int(jmin)), h);
  d.a = 0.5 * (x_max - x_min);
  d.b = refined_maximum([&](double t) { return basis_.evaluate(Parity::odd, cs, t); }, basis_.theta(int(jsig)), h);
  d.D = taylor_deformation(d.a, d.b);
  return d;
}

SurfaceQuadrature CapsuleModel::surface_quadrature(const Eigen::VectorXd& state) const {
  // The meridian's Gauss points swept about the axis by the trapezoidal rule in phi, whose
  // n_phi points integrate exactly the harmonics cos(m phi), |m| <= kLastReportedMode, that the
  // mode projection multiplies an axisymmetric r by.
  constexpr int n_phi = 2 * kLastReportedMode + 2;
  const int n = basis_.nodes();
  const PointSet& pts = diagnostics_points_;
  const Eigen::VectorXd xq = pts.even * state.head(n), sq = pts.odd * state.tail(n);
  const Eigen::VectorXd x_t = pts.even_d1 * state.head(n), s_t = pts.odd_d1 * state.tail(n);
  SurfaceQuadrature s{Eigen::Matrix3Xd(3, pts.size() * n_phi), Eigen::Matrix3Xd(3, pts.size() * n_phi),
                      Eigen::VectorXd(pts.size() * n_phi)};
  for (int p = 0; p < pts.size(); ++p) {
    const double metric = std::hypot(x_t(p), s_t(p));
    for (int k = 0; k < n_phi; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / n_phi, c = std::cos(phi), sn = std::sin(phi);
      const int q = p * n_phi + k;
      s.points.col(q) << xq(p), sq(p) * c, sq(p) * sn;
      s.normals.col(q) << -s_t(p) / metric, x_t(p) / metric * c, x_t(p) / metric * sn;  // outward
      s.weights(q) = pts.weight[p] * sq(p) * metric * 2.0 * std::numbers::pi / n_phi;
    }
  }
  return s;
}

std::vector<std::string> CapsuleModel::timeseries_columns() const {
  std::vector<std::string> columns = shape_columns();
  columns.push_back("dimple");
  return columns;
}

std::vector<double> CapsuleModel::timeseries_row(double t, const Eigen::VectorXd& state) const {
  const ShapeDiagnostics d = diagnostics(state);
  // The first and last nodes are the poles (theta = 0 and pi, on the axis): the thickness there.
  const double axial_half_thickness = 0.5 * (state(basis_.nodes() - 1) - state(0));
  std::vector<double> row = shape_row(t, d, surface_quadrature(state));
  row.push_back(d.a - axial_half_thickness);
  return row;
}

void CapsuleModel::write_snapshot(const std::filesystem::path& dir, double t, const Eigen::VectorXd& state) const {
  const CapsuleEvaluation ev = evaluate(state);
  const MeridianGeometry& g = ev.geometry;
  const MembraneLoads& L = ev.loads;
  const int n = basis_.nodes();
  std::vector<std::vector<double>> rows;
  for (int j = 0; j < n; ++j) {
    rows.push_back({basis_.theta(j), g.x(j), g.sigma(j), g.kappa_s(j), g.kappa_phi(j), L.lambda_s(j), L.lambda_phi(j),
                    L.tau_s(j), L.tau_phi(j), L.m_s(j), L.m_phi(j), L.q(j), L.df_n(j), L.df_t(j), ev.velocity(j),
                    ev.velocity(n + j)});
  }
  write_csv(dir / ("meridian_" + snapshot_stamp(t) + ".csv"),
            {"theta", "x", "sigma", "kappa_s", "kappa_phi", "lambda_s", "lambda_phi", "tau_s", "tau_phi", "m_s",
             "m_phi", "q", "df_n", "df_t", "u_x", "u_sigma"},
            rows);
}

// ---- Checkpoints and checks of the time loop ------------------------------------------------

void CapsuleModel::restore_history(const ModelHistory& history) {
  if (!history.empty()) throw CheckpointError("the checkpoint holds a model history the axisym model does not keep");
}

std::string CapsuleModel::evaluation_trouble() const { return solve_trouble(last_solve_, "GMRES"); }

std::string CapsuleModel::state_trouble(const Eigen::VectorXd& state) const {
  const int n = basis_.nodes();
  const auto point = [&](const Eigen::VectorXd& s, int j) { return Eigen::Vector2d(s(j), s(n + j)); };
  char buf[200];
  for (int j = 1; j + 1 < n; ++j) {
    if (!(state(n + j) > 0.0)) {
      std::snprintf(buf, sizeof buf, "marker crossed the axis: marker %d of %d has sigma = %.3g <= 0", j, n, state(n + j));
      return buf;
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    const double h = (point(state, j + 1) - point(state, j)).norm();
    const double h0 = (point(initial_state_, j + 1) - point(initial_state_, j)).norm();
    if (!(h > kMinSpacingRatio * h0)) {
      std::snprintf(buf, sizeof buf, "markers collapsed: markers %d and %d are %.3g apart (%.3g times the initial spacing)",
                    j, j + 1, h, h / h0);
      return buf;
    }
  }
  // Intervals [j, j+1] and [k, k+1] with k >= j + 2 cross when each separates the other's ends.
  const auto side = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
    const Eigen::Vector2d ab = b - a, ap = p - a;
    return ab(0) * ap(1) - ab(1) * ap(0);
  };
  for (int j = 0; j + 1 < n; ++j) {
    const Eigen::Vector2d a = point(state, j), b = point(state, j + 1);
    for (int k = j + 2; k + 1 < n; ++k) {
      const Eigen::Vector2d c = point(state, k), d = point(state, k + 1);
      if (side(a, b, c) * side(a, b, d) < 0.0 && side(c, d, a) * side(c, d, b) < 0.0) {
        std::snprintf(buf, sizeof buf, "markers crossed: the meridian intervals %d-%d and %d-%d intersect", j, j + 1, k,
                      k + 1);
        return buf;
      }
    }
  }
  return "";
}

}  // namespace bendcap::axisym
