#pragma once
// One-step time integrators for dy/dt = f(t, y) on an Eigen vector state:
//  * euler: explicit Euler, the paper's (section 5);
//  * rk2:   Heun's second-order method;
//  * rk4:   the classical fourth-order Runge-Kutta method;
//  * rkc:   the second-order Runge-Kutta-Chebyshev method (Sommeijer, Shampine & Verwer 1998,
//           J. Comput. Appl. Math. 88, 315), a stabilised explicit method for stiff problems
//           whose Jacobian has a real negative spectrum (bending: rate ~ kappa_B k^3 / mu). Its
//           s stages are stable for dt rho <= 0.65 s^2, rho the spectral radius, so the cost per
//           unit time grows like sqrt(rho) instead of rho. rho is estimated by a nonlinear power
//           method on finite differences of f. The estimate is refreshed after an adaptive number
//           of steps: halved (down to every step) when the last refresh moved rho by more than
//           kRadiusDrift, doubled (up to kMaxRadiusRefresh) when it moved rho by less than a fifth
//           of that; so rho is never stale by much more than kRadiusDrift, which the safety factor
//           1.2 covers. A capsule whose stiffness grows as it deforms (figure 2: rho triples by
//           t = 0.75) needs that at large steps; a fixed refresh every 25 steps fails there.
//           A step that would need more than kMaxStages stages is refused (y unchanged,
//           trouble() says why): so many stages mean a dt far beyond what rkc is for, and the
//           step would take as long as thousands of ordinary ones.
//  * ros2:  the two-stage Rosenbrock method ROS2 (Verwer, Spee, Blom & Hundsdorfer 1999, SIAM J.
//           Sci. Comput. 20), linearly implicit, second order and L-stable:
//             (I - gamma dt J) k1 = f(y),  (I - gamma dt J) k2 = f(y + dt k1) - 2 k1,
//             y += dt (3 k1 + k2) / 2,  gamma = 1 + 1/sqrt(2),
//           J the Jacobian at y, applied as a one-sided difference of f (one evaluation a product),
//           each stage solved by flexible GMRES (common/gmres.hpp) to kStageTolerance,
//           right-preconditioned by the model's stage preconditioner when it has one (the 3D
//           spectral mechanics: threed/stiffness_multigrid.hpp). Its cost per step is 2 + the GMRES
//           iterations, which the preconditioner keeps from growing with the stiffness. A stage
//           that does not converge in kStageIterations refuses the step.
//           With a tolerance (time.tolerance > 0) a step of dt is taken as sub-steps h <= dt whose
//           length follows the local error: ROS2's embedded first-order solution y + h k1 differs
//           from y + h (3 k1 + k2) / 2 by e = h (k1 + k2) / 2 (Verwer et al. 1999), and
//           a sub-step is accepted when |e| <= tolerance |y| (2-norms: the RMS error as a fraction
//           of the state's RMS size, for node positions a fraction of the capsule's size). The next
//           h is h min(5, max(0.2, 0.9 (tolerance |y| / |e|)^(1/2))), carried from step to step; a
//           rejected sub-step, or one whose stage solve did not converge (h / 4), is retried from
//           the same y and f(y). Small sub-steps then take the stiff start of a relaxation, where
//           fixed steps lose accuracy (ROS2's stability function at dt |lambda| ~ 1-10), and long
//           ones the slow approach to equilibrium.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "common/gmres.hpp"
#include "common/parameters.hpp"

namespace bendcap {

/// The stage preconditioner of a model that has none (ros2 then solves its stages unpreconditioned).
struct NoStagePreconditioner {
  LinearOperator operator()(const Eigen::VectorXd&, double) const { return {}; }
};

class TimeStepper {
 public:
  /// tolerance > 0 (ros2 only): sub-steps chosen by the local error (the header); 0: fixed steps.
  explicit TimeStepper(IntegratorKind kind, double tolerance = 0.0) : kind_(kind), tolerance_(tolerance) {}

  /// Advances y from t to t + dt in place; rhs(t, y) returns dy/dt as an Eigen::VectorXd.
  /// preconditioner(y, gamma_dt) (ros2 only) returns an approximate inverse of I - gamma_dt J(y)
  /// as a LinearOperator, or an empty one for none.
  /// A step the integrator refuses (rkc: more than kMaxStages stages; ros2: a stage solve that did
  /// not converge, or with a tolerance a sub-step below kMinSubstep dt) leaves y unchanged and
  /// trouble() non-empty until the next step.
  template <class Rhs, class StagePreconditioner = NoStagePreconditioner>
  void advance(Eigen::VectorXd& y, double t, double dt, Rhs&& rhs, StagePreconditioner&& preconditioner = {});

  /// "" after a step taken, else why the last step was refused and what would cure it.
  const std::string& trouble() const { return trouble_; }

  /// rkc: the most stages of one step.
  static constexpr int kMaxStages = 500;
  /// ros2: the relative residual of each stage solve. Tighter buys nothing at the cases' steps: in
  /// the figure-2 relaxation at level 2, 1e-3 and 1e-6 give a(0.25) to 4e-6, where the step's own
  /// error is 5e-4 (docs/performance.md, "The implicit step").
  static constexpr double kStageTolerance = 1e-3;
  /// ros2: the most GMRES iterations of one stage (no restart before it).
  static constexpr int kStageIterations = 200;
  /// ros2 with a tolerance: the shortest sub-step, as a fraction of dt, before the step is refused.
  static constexpr double kMinSubstep = 1e-8;

  long evaluations() const { return evaluations_; }  ///< rhs calls so far (power iterations included)
  int last_stages() const { return stages_; }        ///< stages of the last (sub-)step (ros2: its evaluations)
  long substeps() const { return substeps_; }        ///< ros2 with a tolerance: sub-steps accepted so far
  long rejections() const { return rejections_; }    ///< ros2 with a tolerance: sub-steps rejected so far
  /// ros2 with a tolerance: the length of the next sub-step to try (0 before the first).
  double substep() const { return substep_; }
  double spectral_radius() const { return rho_; }    ///< rkc: the current estimate of rho

  /// Everything the stepper carries from one step to the next: with it a run continues bit for
  /// bit after a checkpoint (rkc: the spectral radius, the steps since it was estimated, the
  /// refresh interval and the power-method vector; ros2 with a tolerance: the next sub-step and
  /// the sub-step counts; every integrator: the evaluation count and the last stage count).
  struct State {
    double rho = 0.0;
    long steps_since_estimate = kMaxRadiusRefresh;
    long refresh_interval = 1;
    Eigen::VectorXd direction;
    long evaluations = 0;
    int stages = 1;
    double substep = 0.0;
    long substeps = 0;
    long rejections = 0;
  };
  State state() const {
    return {rho_, steps_since_estimate_, refresh_interval_, direction_, evaluations_, stages_, substep_, substeps_,
            rejections_};
  }
  void restore(const State& s) {
    rho_ = s.rho;
    steps_since_estimate_ = s.steps_since_estimate;
    refresh_interval_ = s.refresh_interval;
    direction_ = s.direction;
    evaluations_ = s.evaluations;
    stages_ = s.stages;
    substep_ = s.substep;
    substeps_ = s.substeps;
    rejections_ = s.rejections;
  }

 private:
  template <class Rhs>
  Eigen::VectorXd eval(Rhs& rhs, double t, const Eigen::VectorXd& y) {
    ++evaluations_;
    return rhs(t, y);
  }
  template <class Rhs>
  void estimate_spectral_radius(const Eigen::VectorXd& y, const Eigen::VectorXd& f_y, double t, Rhs& rhs);
  template <class Rhs>
  void advance_rkc(Eigen::VectorXd& y, double t, double dt, Rhs& rhs);
  template <class Rhs, class StagePreconditioner>
  void advance_ros2(Eigen::VectorXd& y, double t, double dt, Rhs& rhs, StagePreconditioner& preconditioner);
  template <class Rhs, class StagePreconditioner>
  void advance_ros2_substeps(Eigen::VectorXd& y, double t, double dt, Rhs& rhs, StagePreconditioner& preconditioner);
  template <class Rhs, class StagePreconditioner>
  std::string ros2_stages(const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double t, double h, Rhs& rhs,
                          StagePreconditioner& preconditioner, Eigen::VectorXd& k1, Eigen::VectorXd& k2);

  static constexpr long kMaxRadiusRefresh = 25;  // the most steps between spectral-radius estimates
  static constexpr double kRadiusDrift = 0.1;    // relative change of rho that halves the interval
  IntegratorKind kind_;
  double tolerance_;  // ros2: the local error of a sub-step relative to |y|; 0: fixed steps
  long evaluations_ = 0;
  int stages_ = 1;
  double rho_ = 0.0;
  long steps_since_estimate_ = kMaxRadiusRefresh;
  long refresh_interval_ = 1;  // steps between estimates, adapted to how fast rho changes
  Eigen::VectorXd direction_;  // power-method vector, kept between estimates
  std::string trouble_;        // why the last step was refused ("" when it was taken)
  double substep_ = 0.0;       // ros2 with a tolerance: the next sub-step to try (0: none yet)
  long substeps_ = 0, rejections_ = 0;
};

template <class Rhs, class StagePreconditioner>
void TimeStepper::advance(Eigen::VectorXd& y, double t, double dt, Rhs&& rhs, StagePreconditioner&& preconditioner) {
  trouble_.clear();
  switch (kind_) {
    case IntegratorKind::euler:
      stages_ = 1;
      y += dt * eval(rhs, t, y);
      return;
    case IntegratorKind::rk2: {
      stages_ = 2;
      const Eigen::VectorXd k1 = eval(rhs, t, y);
      const Eigen::VectorXd k2 = eval(rhs, t + dt, Eigen::VectorXd(y + dt * k1));
      y += 0.5 * dt * (k1 + k2);
      return;
    }
    case IntegratorKind::rk4: {
      stages_ = 4;
      const Eigen::VectorXd k1 = eval(rhs, t, y);
      const Eigen::VectorXd k2 = eval(rhs, t + 0.5 * dt, Eigen::VectorXd(y + 0.5 * dt * k1));
      const Eigen::VectorXd k3 = eval(rhs, t + 0.5 * dt, Eigen::VectorXd(y + 0.5 * dt * k2));
      const Eigen::VectorXd k4 = eval(rhs, t + dt, Eigen::VectorXd(y + dt * k3));
      y += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      return;
    }
    case IntegratorKind::rkc:
      advance_rkc(y, t, dt, rhs);
      return;
    case IntegratorKind::ros2:
      advance_ros2(y, t, dt, rhs, preconditioner);
      return;
  }
}

template <class Rhs>
void TimeStepper::estimate_spectral_radius(const Eigen::VectorXd& y, const Eigen::VectorXd& f_y, double t, Rhs& rhs) {
  // Nonlinear power method: J v ~ (f(y + delta v) - f(y)) / delta, |v| = delta = sqrt(eps) |y|.
  const double delta = 1e-7 * std::max(1.0, y.norm());
  if (direction_.size() != y.size()) {
    direction_ = Eigen::VectorXd::LinSpaced(y.size(), 1.0, 2.0).array().sin();  // deterministic start
    direction_.normalize();
  }
  // The first estimate iterates from scratch, later ones are warm-started from the last vector.
  // The Rayleigh-quotient-like norm approaches rho from below, so iterate until it settles to
  // 0.1 % and keep the largest value seen.
  const bool first = rho_ == 0.0;
  const int min_iterations = first ? 10 : 3, max_iterations = first ? 60 : 12;
  double estimate = 0.0, previous = 0.0;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd Jv = (eval(rhs, t, Eigen::VectorXd(y + delta * direction_)) - f_y) / delta;
    const double norm = Jv.norm();
    if (!(norm > 0.0)) break;
    estimate = std::max(estimate, norm);
    direction_ = Jv / norm;
    if (it + 1 >= min_iterations && std::abs(norm - previous) < 1e-3 * norm) break;
    previous = norm;
  }
  const double rho = 1.2 * estimate;  // safety factor (SSV98)
  if (rho_ > 0.0) {
    const double drift = std::abs(rho / rho_ - 1.0);
    if (drift > kRadiusDrift)
      refresh_interval_ = std::max(1L, refresh_interval_ / 2);
    else if (drift < 0.2 * kRadiusDrift)
      refresh_interval_ = std::min(kMaxRadiusRefresh, 2 * refresh_interval_);
  }
  rho_ = rho;
  steps_since_estimate_ = 0;
}

template <class Rhs>
void TimeStepper::advance_rkc(Eigen::VectorXd& y, double t, double dt, Rhs& rhs) {
  const Eigen::VectorXd f0 = eval(rhs, t, y);
  if (steps_since_estimate_ >= refresh_interval_) estimate_spectral_radius(y, f0, t, rhs);
  ++steps_since_estimate_;
  // Stages: dt rho <= beta(s) ~ 0.653 s^2 for the damping eps = 2/13 (SSV98, eq. 2.8). SSV98 take
  // s = 1 + floor(sqrt(1 + 1.54 dt rho)), which meets it; the ceiling here adds a stage in most
  // steps (5 % more evaluations), a margin the weak bending operator needs: its Jacobian has complex
  // eigenvalues, and with the floor the figure-2 run at dt = 0.025 diverges at t = 0.6.
  // In double first: a huge or non-finite rho must not overflow the int (NaN fails the test).
  const double needed = 1.0 + std::ceil(std::sqrt(1.0 + 1.54 * dt * rho_));
  if (!(needed <= kMaxStages)) {
    // The largest step kMaxStages stages allow, sqrt(1 + 1.54 dt rho) <= kMaxStages - 1, less 1 %
    // so that the value printed to 3 digits still fits.
    const double dt_max = 0.99 * (double(kMaxStages - 1) * (kMaxStages - 1) - 1.0) / (1.54 * rho_);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "rkc step refused: the spectral radius estimate %.4g at dt = %.4g needs %.4g stages (at most %d); "
                  "the cure: time.dt <= %.3g, or another time.integrator",
                  rho_, dt, needed, kMaxStages, dt_max);
    trouble_ = buf;
    return;
  }
  const int s = std::max(2, static_cast<int>(needed));
  stages_ = s;
  const double eps = 2.0 / 13.0;
  const double w0 = 1.0 + eps / (s * s);
  // Chebyshev polynomials T_j(w0) and their first two derivatives, j = 0..s.
  Eigen::VectorXd T(s + 1), dT(s + 1), ddT(s + 1);
  T(0) = 1.0, T(1) = w0, dT(0) = 0.0, dT(1) = 1.0, ddT(0) = 0.0, ddT(1) = 0.0;
  for (int j = 2; j <= s; ++j) {
    T(j) = 2.0 * w0 * T(j - 1) - T(j - 2);
    dT(j) = 2.0 * T(j - 1) + 2.0 * w0 * dT(j - 1) - dT(j - 2);
    ddT(j) = 4.0 * dT(j - 1) + 2.0 * w0 * ddT(j - 1) - ddT(j - 2);
  }
  const double w1 = dT(s) / ddT(s);
  // b_j = T_j'' / T_j'^2 (j >= 2), b_0 = b_1 = b_2; a_j = 1 - b_j T_j.
  Eigen::VectorXd b(s + 1);
  for (int j = 2; j <= s; ++j) b(j) = ddT(j) / (dT(j) * dT(j));
  b(0) = b(1) = b(2);
  auto a = [&](int j) { return 1.0 - b(j) * T(j); };
  // Y_1 = Y_0 + mu~_1 dt f(Y_0); Y_j = (1 - mu_j - nu_j) Y_0 + mu_j Y_{j-1} + nu_j Y_{j-2}
  //                                + mu~_j dt f(Y_{j-1}) + gamma~_j dt f(Y_0).
  // Stage j sits at t + c_j dt with c_j = T_j'(w0) T_s''(w0) / (T_j''(w0) T_s'(w0)) ~ (j^2 - 1)/(s^2 - 1).
  Eigen::VectorXd y_prev2 = y;
  Eigen::VectorXd y_prev = y + (b(1) * w1 * dt) * f0;
  double c_prev2 = 0.0, c_prev = b(1) * w1;
  for (int j = 2; j <= s; ++j) {
    const double mu = 2.0 * b(j) * w0 / b(j - 1);
    const double nu = -b(j) / b(j - 2);
    const double mu_t = 2.0 * b(j) * w1 / b(j - 1);
    const double gamma_t = -a(j - 1) * mu_t;
    const Eigen::VectorXd f = eval(rhs, t + c_prev * dt, y_prev);
    Eigen::VectorXd y_j = (1.0 - mu - nu) * y + mu * y_prev + nu * y_prev2 + (mu_t * dt) * f + (gamma_t * dt) * f0;
    const double c_j = mu * c_prev + nu * c_prev2 + mu_t + gamma_t;
    y_prev2 = std::move(y_prev);
    y_prev = std::move(y_j);
    c_prev2 = c_prev;
    c_prev = c_j;
  }
  y = std::move(y_prev);
}

template <class Rhs, class StagePreconditioner>
std::string TimeStepper::ros2_stages(const Eigen::VectorXd& y, const Eigen::VectorXd& f0, double t, double h, Rhs& rhs,
                                     StagePreconditioner& preconditioner, Eigen::VectorXd& k1, Eigen::VectorXd& k2) {
  const double gamma = 1.0 + 1.0 / std::sqrt(2.0);
  // (I - gamma h J) v with J v = (f(y + eps v) - f(y)) / eps, |eps v| = sqrt(machine eps) max(1, |y|).
  const double step = 1e-7 * std::max(1.0, y.norm());
  const LinearOperator stage_matrix = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    const double norm = v.norm();
    if (norm == 0.0) return v;
    const double eps = step / norm;
    return v - (gamma * h / eps) * (eval(rhs, t, Eigen::VectorXd(y + eps * v)) - f0);
  };
  const LinearOperator P = preconditioner(y, gamma * h);
  GmresOptions options;
  options.restart = options.max_iterations = kStageIterations;
  options.tolerance = kStageTolerance;
  auto unsolved = [&](const SolveReport& report, int stage) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "stage %d's linear solve did not converge (%d GMRES iterations, residual %.3g, tolerance %.3g)",
                  stage, report.iterations, report.residual, kStageTolerance);
    return std::string(buf);
  };
  k1.resize(0), k2.resize(0);  // zero initial guesses
  if (const SolveReport report = gmres(stage_matrix, f0, k1, options, P); !report.converged) return unsolved(report, 1);
  const Eigen::VectorXd f1 = eval(rhs, t + h, Eigen::VectorXd(y + h * k1));
  if (const SolveReport report = gmres(stage_matrix, Eigen::VectorXd(f1 - 2.0 * k1), k2, options, P); !report.converged)
    return unsolved(report, 2);
  return "";
}

template <class Rhs, class StagePreconditioner>
void TimeStepper::advance_ros2(Eigen::VectorXd& y, double t, double dt, Rhs& rhs, StagePreconditioner& preconditioner) {
  if (tolerance_ > 0.0) return advance_ros2_substeps(y, t, dt, rhs, preconditioner);
  const long start = evaluations_;
  const Eigen::VectorXd f0 = eval(rhs, t, y);
  Eigen::VectorXd k1, k2;
  if (const std::string unsolved = ros2_stages(y, f0, t, dt, rhs, preconditioner, k1, k2); !unsolved.empty()) {
    trouble_ = "ros2 step refused: " + unsolved + "; the cure: a smaller time.dt, or time.tolerance > 0";
    return;
  }
  y += dt * (1.5 * k1 + 0.5 * k2);
  stages_ = static_cast<int>(evaluations_ - start);
}

template <class Rhs, class StagePreconditioner>
void TimeStepper::advance_ros2_substeps(Eigen::VectorXd& y, double t, double dt, Rhs& rhs,
                                        StagePreconditioner& preconditioner) {
  const Eigen::VectorXd y_start = y;  // where a refused step leaves y
  Eigen::VectorXd f0 = eval(rhs, t, y);
  // The first sub-step: the time |f| takes to move y by a hundredth of |y| (Hairer, Norsett &
  // Wanner, Solving ODEs I, section II.4), at most dt; the controller lengthens it from there.
  if (substep_ == 0.0) substep_ = f0.norm() > 0.0 ? std::min(dt, 0.01 * y.norm() / f0.norm()) : dt;
  double done = 0.0;
  Eigen::VectorXd k1, k2;
  for (;;) {
    const double remaining = dt - done;
    const bool last = substep_ >= remaining;
    // A sub-step that would leave a sliver of the step (under a fifth of itself) takes half of
    // what remains instead, so that the last two are alike.
    double h = last ? remaining : substep_;
    if (!last && remaining - substep_ < 0.2 * substep_) h = 0.5 * remaining;
    const long start = evaluations_;
    const std::string unsolved = ros2_stages(y, f0, t + done, h, rhs, preconditioner, k1, k2);
    // The local error estimate relative to tolerance |y|: accepted at <= 1.
    const double error = unsolved.empty() ? 0.5 * h * (k1 + k2).norm() / (tolerance_ * std::max(y.norm(), 1e-300))
                                          : std::numeric_limits<double>::infinity();
    const double factor =
        unsolved.empty() && std::isfinite(error) ? std::clamp(0.9 / std::sqrt(std::max(error, 1e-10)), 0.2, 5.0) : 0.25;
    if (error <= 1.0) {
      y += h * (1.5 * k1 + 0.5 * k2);
      ++substeps_;
      stages_ = static_cast<int>(evaluations_ - start) + 1;  // with its f(y)
      // A sub-step cut short to fit the step argues for a longer one only when it would grow.
      substep_ = h < substep_ && factor > 1.0 ? std::max(substep_, factor * h) : factor * h;
      if (last) return;
      done += h;
      f0 = eval(rhs, t + done, y);
      continue;
    }
    ++rejections_;
    substep_ = factor * h;
    if (substep_ < kMinSubstep * dt) {
      const std::string last_try = unsolved.empty() ? "local error " + std::to_string(error) + " tolerances" : unsolved;
      char buf[160];
      std::snprintf(buf, sizeof buf, "ros2 step refused: its sub-steps shrank below %.3g at t = %.10g", kMinSubstep * dt,
                    t + done);
      trouble_ = std::string(buf) + " (the last: " + last_try +
                 "); the cure: a larger time.tolerance, or a finer mesh if the shape is no longer resolved";
      y = y_start;
      return;
    }
  }
}

}  // namespace bendcap
