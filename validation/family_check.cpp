// A family of runs that differ in one physical group (the paper's figures 3-8: capsules in shear
// at several bending moduli): the `columns` of timeseries.csv against time overlaid, the z = 0
// traces at the `times` (default: the end of the runs), and the final values of the columns
// against the family's `parameter`.
//
// Metrics:
//   final_drift         per run: |c(t_end) - c(t_end - drift_window)| of the first column, whether
//                       the run has become stationary
//   monotone_violation  the largest step of the first column's final value against the expected
//                       `order` ("decreasing" or "increasing") over the runs in the listed order
//                       (reported for the last run)

#include <algorithm>
#include <cmath>

#include "validation/checks.hpp"

namespace bendcap::validation {
namespace {

/// The family's parameter of a run, from its resolved configuration.
double parameter_of(const RunData& r, const std::string& parameter) {
  if (parameter == "kappa_hat") {  // kappa_hat = kappa_B / (a_eq^2 E_s), section 6 of [Pozrikidis2001]
    const double radius = r.param("shape", "equivalent_radius", 1.0);
    return r.param("bending", "modulus", 0.0) / (radius * radius * r.param("membrane", "elastic_modulus", 0.0));
  }
  if (parameter == "G") return r.param("fluid", "viscosity", 1.0) * r.param("flow", "rate", 1.0) *
                               r.param("shape", "equivalent_radius", 1.0) / r.param("membrane", "elastic_modulus", 0.0);
  if (parameter == "lambda") return r.param("fluid", "viscosity_ratio", 1.0);
  throw std::runtime_error("family check: unknown parameter '" + parameter + "' (kappa_hat, G or lambda)");
}

std::string symbol_of(const std::string& parameter) {
  return parameter == "kappa_hat" ? "κ̂_B" : parameter == "lambda" ? "λ" : parameter;
}

}  // namespace

void evaluate_family(const Check& check, const Loaded& runs, CheckResult& result) {
  const std::vector<std::string> columns = check.texts("columns");
  if (columns.empty()) throw std::runtime_error("a family check needs columns = [\"D_xy\", ...]");
  const std::string parameter = check.text("parameter", "kappa_hat");
  const std::string order = check.text("order", "decreasing");
  if (order != "decreasing" && order != "increasing")
    throw std::runtime_error("family check: order must be \"decreasing\" or \"increasing\" (got \"" + order + "\")");
  const double window = check.number("drift_window", 1.0);
  const std::string time_label = check.text("time_unit", "kt");

  std::vector<std::string> legends;
  std::vector<double> values;
  for (const RunData& r : runs) {
    values.push_back(parameter_of(r, parameter));
    legends.push_back(symbol_of(parameter) + " = " + fmt(values.back(), 4));
  }

  // Stationarity and the order of the final values.
  double violation = 0.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto& t = runs[i].series.column("t");
    const auto& c = runs[i].series.column(columns.front());
    set_metric(check, result, "final_drift", check.runs[i].label, std::abs(c.back() - interpolate(t, c, t.back() - window)));
    if (i == 0) continue;
    const double step = c.back() - runs[i - 1].series.column(columns.front()).back();
    violation = std::max(violation, order == "decreasing" ? step : -step);
  }
  set_metric(check, result, "monotone_violation", check.runs.back().label, violation);

  TextTable finals;
  finals.caption = "Values at the end of each run (t = " + time_label + " at the last row)";
  finals.header = {"run", symbol_of(parameter), "t end"};
  for (const std::string& c : columns) finals.header.push_back(c);
  for (size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::string> row = {check.runs[i].label, fmt(values[i], 4), fmt(runs[i].t_end(), 4)};
    for (const std::string& c : columns) row.push_back(fmt(runs[i].series.column(c).back(), 5));
    finals.rows.push_back(row);
  }
  result.tables.push_back(finals);

  Figure histories;
  histories.file = check.name + "_histories.png";
  histories.caption = "The family's histories (" + time_label + ")";
  for (const std::string& c : columns) {
    Panel p;
    p.title = c + "(" + time_label + ")";
    p.xlabel = time_label;
    p.ylabel = c;
    for (size_t i = 0; i < runs.size(); ++i)
      p.series.push_back({legends[i], runs[i].series.column("t"), runs[i].series.column(c), "-", static_cast<int>(i)});
    histories.panels.push_back(p);
  }
  result.figures.push_back(histories);

  Figure traces;
  traces.file = check.name + "_traces.png";
  traces.caption = "z = 0 traces in the (x, y)-plane";
  std::vector<double> times = check.numbers("times");
  if (times.empty()) {
    double t_end = 1e300;
    for (const RunData& r : runs) t_end = std::min(t_end, r.t_end());
    times = {t_end};
  }
  for (double tq : times) {
    Panel p;
    p.title = time_label + " = " + fmt(tq, 3);
    p.xlabel = "x  [a_eq]";
    p.ylabel = "y  [a_eq]";
    p.equal_aspect = true;
    for (size_t i = 0; i < runs.size(); ++i) {
      const auto o = runs[i].outline_at(tq);
      if (!o) {
        result.notes.push_back(legends[i] + ": no snapshot at " + time_label + " = " + fmt(tq, 3) + " (set output.snapshots)");
        continue;
      }
      p.series.push_back({legends[i], o->x, o->y, "-", static_cast<int>(i)});
    }
    traces.panels.push_back(p);
  }
  result.figures.push_back(traces);

  Figure against;
  against.file = check.name + "_finals.png";
  against.caption = "Final values against " + symbol_of(parameter);
  for (const std::string& c : columns) {
    Panel p;
    p.title = c + " at the end";
    p.xlabel = symbol_of(parameter);
    p.ylabel = c;
    Series s{c, values, {}, "o-", 0};
    for (const RunData& r : runs) s.y.push_back(r.series.column(c).back());
    p.series.push_back(s);
    against.panels.push_back(p);
  }
  result.figures.push_back(against);
}

}  // namespace bendcap::validation
