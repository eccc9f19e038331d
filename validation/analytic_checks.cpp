// Checks against closed-form theory: the l = 2 relaxation rates (fit of the exponential decay of
// D(t)) and steady small deformation in shear (mean of D_xy over a window).

#include <cmath>

#include "validation/checks.hpp"
#include "validation/theory.hpp"

namespace bendcap::validation {
namespace {

std::pair<double, double> window_of(const Check& check, const RunData& run) {
  const std::vector<double> w = check.numbers("window");
  if (w.size() == 2) return {w[0], w[1]};
  return {0.0, run.t_end()};
}

struct Fit {
  double rate = 0, ln_D0 = 0;
  int points = 0;
};

// Least squares of ln y = ln y0 - s t over the rows with t in [t0, t1], y the column `column`.
Fit fit_decay(const RunData& run, const std::string& column, double t0, double t1) {
  const auto& t = run.series.column("t");
  const auto& values = run.series.column(column);
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 - 1e-12 || t[i] > t1 + 1e-12 || !(values[i] > 0)) continue;
    const double y = std::log(values[i]);
    n += 1, st += t[i], sy += y, stt += t[i] * t[i], sty += t[i] * y;
  }
  if (n < 3) throw std::runtime_error("fewer than 3 rows of timeseries.csv in the fit window");
  const double slope = (n * sty - st * sy) / (n * stt - st * st);
  return {-slope, (sy - slope * st) / n, static_cast<int>(n)};
}

// The column a rate check fits: D, or for the theory "bending_mode" the amplitude mode_l of the
// degree of the run's one shape mode.
std::string fitted_column(const std::string& theory, const RunData& run) {
  return theory == "bending_mode" ? "mode_" + std::to_string(single_mode_degree(run)) : "D";
}

}  // namespace

void evaluate_rate(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  const std::string theory = check.text("theory");
  TextTable table;
  table.caption = "Decay rate, least-squares fit of the log of the column against t; theory " + theory_formula(theory);
  table.header = {"run", "resolution", "column", "fit window", "rows", "measured s", "theory s", "rel. error"};
  Figure fig;
  fig.file = check.name + "_decay.png";
  fig.caption = "The fitted column on a log scale with the theory decay y(0) exp(-s t) (" + theory_formula(theory) + ")";
  Panel p;
  const bool mode_theory = theory == "bending_mode";  // fits mode_l, not D
  p.title = mode_theory ? "shape-mode decay" : "l = 2 mode decay";
  p.xlabel = "t  [" + check.text("time_unit", "μ a / γ") + "]";
  p.ylabel = mode_theory ? "mode amplitude A_l" : "D = |a - b| / (a + b)";
  p.log_y = true;
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunData& r = runs[i];
    const auto [t0, t1] = window_of(check, r);
    const std::string column = fitted_column(theory, r);
    const Fit fit = fit_decay(r, column, t0, t1);
    const double s_theory = theory_value(theory, r);
    const double err = std::abs(fit.rate / s_theory - 1.0);
    set_metric(check, result, "rel_error_rate", check.runs[i].label, err);
    set_metric(check, result, "rate", check.runs[i].label, fit.rate);
    table.rows.push_back({check.runs[i].label, r.resolution(), column, "[" + fmt(t0, 3) + ", " + fmt(t1, 3) + "]",
                          std::to_string(fit.points), fmt(fit.rate, 7), fmt(s_theory, 7), fmt(err, 3)});
    const auto& t = r.series.column("t");
    p.series.push_back({check.runs[i].label + ", " + column + ", λ = " + fmt(r.params.fluid.viscosity_ratio, 3), t, r.series.column(column),
                        i == 0 ? "-" : "--", static_cast<int>(i)});
    Series th{"theory: s = " + fmt(s_theory, 5) + " (λ = " + fmt(r.params.fluid.viscosity_ratio, 3) + ")", {}, {}, ":",
              runs.size() == 1 ? 9 : static_cast<int>(i)};
    const double y0 = r.series.column(column).front();
    for (double tt : t) th.x.push_back(tt), th.y.push_back(y0 * std::exp(-s_theory * tt));
    p.series.push_back(th);
  }
  fig.panels.push_back(p);
  result.tables.push_back(table);
  result.figures.push_back(fig);
}

void evaluate_steady(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  const std::string theory = check.text("theory");
  const std::string column = check.text("column", "D_xy");
  TextTable table;
  table.caption = "Mean of " + column + " over the window against " + theory_formula(theory);
  table.header = {"run", "resolution", "window", "mean " + column, "theory", "rel. error"};
  Figure fig;
  fig.file = check.name + "_steady.png";
  fig.caption = column + "(t) with the theory value; the averaging window is marked";
  Panel p;
  p.title = column + "(t)";
  p.xlabel = "t  [" + check.text("time_unit", "1/k") + "]";
  p.ylabel = column;
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunData& r = runs[i];
    const auto [t0, t1] = window_of(check, r);
    const auto& t = r.series.column("t");
    const auto& y = r.series.column(column);
    double sum = 0;
    int n = 0;
    for (size_t j = 0; j < t.size(); ++j)
      if (t[j] >= t0 - 1e-12 && t[j] <= t1 + 1e-12) sum += y[j], ++n;
    if (n == 0) throw std::runtime_error("no rows in the averaging window");
    const double mean = sum / n, th = theory_value(theory, r);
    const double err = std::abs(mean / th - 1.0);
    set_metric(check, result, "rel_error", check.runs[i].label, err);
    table.rows.push_back({check.runs[i].label, r.resolution(), "[" + fmt(t0, 3) + ", " + fmt(t1, 3) + "]", fmt(mean),
                          fmt(th), fmt(err, 3)});
    p.series.push_back({r.resolution(), t, y, "-", static_cast<int>(i)});
    p.series.push_back({"theory " + theory_formula(theory) + " = " + fmt(th, 4), {t.front(), t.back()}, {th, th}, ":", 9});
    p.series.push_back({"averaging window", {t0, t1}, {mean, mean}, "o-", 3});
  }
  fig.panels.push_back(p);
  result.tables.push_back(table);
  result.figures.push_back(fig);
}

}  // namespace bendcap::validation
