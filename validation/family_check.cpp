// A family of runs that differ in one physical group (the paper's figures 3-8: capsules in shear
// at several bending moduli): the `columns` of timeseries.csv against time overlaid, the z = 0
// traces at the `times` (default: each run at its own end), and the final values of the columns
// against the family's `parameter`.
//
// Metrics:
//   final_drift         per run: |c(t_end) - c(t_end - drift_window)| of the first column, whether
//                       the run has become stationary
//   monotone_violation  the largest step of the first column's final value (its value at the time
//                       `order_at`, if given: runs that end at different times) against the
//                       expected `order` ("decreasing" or "increasing") over the runs in the listed
//                       order (reported for the last run)
//   max_difference      per run after the first: the largest |c(t) - c_first(t)| of the first
//                       column over the times both runs reach, at this run's rows (a family over
//                       discretization.level: how far the coarser result is from the finer)
// A run's "final" values (metrics, table, panels) are means over its last drift_window: theta_xy
// jumps by a few degrees as the longest radius of the trace moves from node to node. With
// `window_end` they are taken over [window_end - drift_window, window_end] instead, final_drift
// too: for runs that go on past the stretch where they are stationary and clean.

#include <algorithm>
#include <cmath>

#include "validation/checks.hpp"

namespace bendcap::validation {
namespace {

/// The family's parameter of a run, from its resolved configuration: a derived group or any
/// numeric "section.key" (e.g. "discretization.level").
double parameter_of(const RunData& r, const std::string& parameter) {
  // The derived groups as the solvers compute them (derived_groups, section 6 of [Pozrikidis2001]).
  const DerivedGroups groups = derived_groups(r.params);
  if (parameter == "kappa_hat") return groups.kappa_hat;
  if (parameter == "G") return groups.capillary_G;
  if (parameter == "lambda") return groups.lambda;
  if (const size_t dot = parameter.find('.'); dot != std::string::npos) {
    const double value = r.param(parameter.substr(0, dot), parameter.substr(dot + 1), std::nan(""));
    if (!std::isnan(value)) return value;
  }
  throw std::runtime_error("family check: unknown parameter '" + parameter +
                           "' (kappa_hat, G, lambda or a numeric section.key of the configuration)");
}

/// The points k of a plotted history with keep(k).
template <class Keep>
void keep_points(Series& s, Keep keep) {
  Series kept{s.label, {}, {}, s.style, s.color};
  for (size_t k = 0; k < s.x.size(); ++k)
    if (keep(k)) kept.x.push_back(s.x[k]), kept.y.push_back(s.y[k]);
  s = std::move(kept);
}

std::string axis_label(const std::string& column) {
  if (column == "D_xy") return "D_xy = (A - B)/(A + B)";
  if (column == "theta_xy") return "theta_xy  [degrees]";
  if (column == "tt_frequency" || column == "tt_frequency_orbit") return "f = 4 pi / (k T)";
  return column;
}

std::string symbol_of(const std::string& parameter) {
  if (parameter == "kappa_hat") return "κ̂_B";
  if (parameter == "lambda") return "λ";
  return parameter.substr(parameter.find('.') + 1);  // "discretization.level": "level"
}

/// What a family check asks for, read from its suite entry.
struct FamilyOptions {
  std::vector<std::string> columns;  ///< the first one is checked, all are tabled and plotted
  std::string parameter;             ///< what varies across the runs (kappa_hat, G, lambda, section.key)
  std::string order;                 ///< "decreasing" or "increasing" along the runs
  double window;                     ///< the drift and final-mean window
  double window_end;                 ///< NaN: each run's end
  double order_at;                   ///< NaN: order the final means; else the values at this time
  std::string time_label;
  std::vector<double> times;         ///< the trace panels; empty: each run at its end
};

FamilyOptions family_options(const Check& check) {
  FamilyOptions o;
  o.columns = check.texts("columns");
  if (o.columns.empty()) throw std::runtime_error("a family check needs columns = [\"D_xy\", ...]");
  o.parameter = check.text("parameter", "kappa_hat");
  o.order = check.text("order", "decreasing");
  if (o.order != "decreasing" && o.order != "increasing")
    throw std::runtime_error("family check: order must be \"decreasing\" or \"increasing\" (got \"" + o.order + "\")");
  o.window = check.number("drift_window", 1.0);
  o.time_label = check.text("time_unit", "kt");
  o.window_end = check.number("window_end", std::nan(""));
  o.order_at = check.number("order_at", std::nan(""));
  o.times = check.numbers("times");
  return o;
}

/// The end of a run's "final" window: its end, or window_end.
double final_time(const FamilyOptions& o, const RunData& r) {
  if (std::isnan(o.window_end)) return r.t_end();
  if (o.window_end > r.t_end() + 1e-9)
    throw std::runtime_error("family check: window_end = " + fmt(o.window_end) + " is past the end of a run (" +
                             fmt(r.t_end()) + ")");
  return o.window_end;
}

double final_mean(const FamilyOptions& o, const RunData& r, const std::string& column) {
  return window_mean(r, column, o.window, final_time(o, r));
}

/// The value the order is checked on: the final mean, or the value at order_at.
double ordered_value(const FamilyOptions& o, const RunData& r) {
  if (std::isnan(o.order_at)) return final_mean(o, r, o.columns.front());
  if (o.order_at > r.t_end() + 1e-9)
    throw std::runtime_error("family check: order_at = " + fmt(o.order_at) + " is past the end of a run (" +
                             fmt(r.t_end()) + ")");
  return interpolate(r.series.column("t"), r.series.column(o.columns.front()), o.order_at);
}

/// final_drift of each run, monotone_violation of the order, max_difference of each run from the first.
void set_family_metrics(const Check& check, const FamilyOptions& o, const LoadedRuns& runs, CheckResult& result) {
  double violation = 0.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto& t = runs[i].series.column("t");
    const auto& c = runs[i].series.column(o.columns.front());
    const double t1 = final_time(o, runs[i]);
    set_metric(check, result, "final_drift", check.runs[i].label, std::abs(interpolate(t, c, t1) - interpolate(t, c, t1 - o.window)));
    if (i == 0) continue;
    const double step = ordered_value(o, runs[i]) - ordered_value(o, runs[i - 1]);
    violation = std::max(violation, o.order == "decreasing" ? step : -step);
  }
  set_metric(check, result, "monotone_violation", check.runs.back().label, violation);
  const auto& t_first = runs[0].series.column("t");
  const auto& c_first = runs[0].series.column(o.columns.front());
  for (size_t i = 1; i < runs.size(); ++i) {
    const auto& t = runs[i].series.column("t");
    const auto& c = runs[i].series.column(o.columns.front());
    double difference = 0.0;
    for (size_t k = 0; k < t.size() && t[k] <= t_first.back() + 1e-9; ++k)
      difference = std::max(difference, std::abs(c[k] - interpolate(t_first, c_first, t[k])));
    set_metric(check, result, "max_difference", check.runs[i].label, difference);
  }
}

/// "over the last W of kt" or "over kt in [a, b]": the final window in words.
std::string window_words(const FamilyOptions& o) {
  return std::isnan(o.window_end) ? "over the last " + fmt(o.window, 3) + " of " + o.time_label
                                  : "over " + o.time_label + " in [" + fmt(o.window_end - o.window, 4) + ", " +
                                        fmt(o.window_end, 4) + "]";
}

TextTable finals_table(const Check& check, const FamilyOptions& o, const LoadedRuns& runs, const std::vector<double>& values) {
  TextTable finals;
  finals.caption = std::isnan(o.window_end) ? "Values at the end of each run: means over its last " + fmt(o.window, 3) +
                                                  " of " + o.time_label
                                            : "Values of each run: means " + window_words(o);
  finals.header = {"run", symbol_of(o.parameter), "t end"};
  for (const std::string& c : o.columns) finals.header.push_back(c);
  for (size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::string> row = {check.runs[i].label, fmt(values[i], 4), fmt(runs[i].t_end(), 4)};
    for (const std::string& c : o.columns) row.push_back(fmt(final_mean(o, runs[i], c), 5));
    finals.rows.push_back(row);
  }
  return finals;
}

Figure histories_figure(const Check& check, const FamilyOptions& o, const LoadedRuns& runs,
                        const std::vector<std::string>& legends) {
  Figure histories;
  histories.file = check.name + "_histories.png";
  histories.caption = "The family's histories (" + o.time_label + ")";
  for (const std::string& c : o.columns) {
    Panel p;
    p.title = c + "(" + o.time_label + ")";
    p.xlabel = o.time_label;
    p.ylabel = axis_label(c);
    for (size_t i = 0; i < runs.size(); ++i) {
      Series s{legends[i], runs[i].series.column("t"), runs[i].series.column(c), "-", static_cast<int>(i)};
      // theta_xy is undefined while the z = 0 trace is a circle (a sphere at t = 0): D_xy below
      // 1e-3, where the direction of the longest radius is noise. tt_frequency is 0 until the
      // tracked point has made its first half revolution, tt_frequency_orbit in the first row: not
      // yet measured.
      if (c == "theta_xy" && runs[i].series.has("D_xy"))
        keep_points(s, [&D_xy = runs[i].series.column("D_xy")](size_t k) { return D_xy[k] >= 1e-3; });
      if (c == "tt_frequency" || c == "tt_frequency_orbit") keep_points(s, [&s](size_t k) { return s.y[k] > 0.0; });
      p.series.push_back(std::move(s));
    }
    histories.panels.push_back(p);
  }
  return histories;
}

/// One panel per time of `times`, or (none given) one with each run at its own end; a run without
/// a snapshot there gets a note.
Figure traces_figure(const Check& check, const FamilyOptions& o, const LoadedRuns& runs,
                     const std::vector<std::string>& legends, CheckResult& result) {
  Figure traces;
  traces.file = check.name + "_traces.png";
  traces.caption = "z = 0 traces in the (x, y)-plane";
  const bool at_ends = o.times.empty();
  for (double tq : at_ends ? std::vector<double>{0.0} : o.times) {
    Panel p;
    p.title = at_ends ? "at the end of each run" : o.time_label + " = " + fmt(tq, 3);
    p.xlabel = "x  [a_eq]";
    p.ylabel = "y  [a_eq]";
    p.equal_aspect = true;
    for (size_t i = 0; i < runs.size(); ++i) {
      const double t = at_ends ? runs[i].t_end() : tq;
      const auto outline = runs[i].outline_at(t);
      if (!outline) {
        result.notes.push_back(legends[i] + ": no snapshot at " + o.time_label + " = " + fmt(t, 3) + " (set output.snapshots)");
        continue;
      }
      p.series.push_back({legends[i] + (at_ends ? ", " + o.time_label + " = " + fmt(t, 3) : ""), outline->x, outline->y,
                          "-", static_cast<int>(i)});
    }
    traces.panels.push_back(p);
  }
  return traces;
}

Figure finals_figure(const Check& check, const FamilyOptions& o, const LoadedRuns& runs, const std::vector<double>& values) {
  Figure against;
  against.file = check.name + "_finals.png";
  against.caption = "Final values against " + symbol_of(o.parameter);
  for (const std::string& c : o.columns) {
    Panel p;
    p.title = std::isnan(o.window_end) ? c + " at the end (mean " + window_words(o) + ")" : c + " (mean " + window_words(o) + ")";
    p.xlabel = symbol_of(o.parameter);
    p.ylabel = axis_label(c);
    Series s{c, values, {}, "o-", 0};
    for (const RunData& r : runs) s.y.push_back(final_mean(o, r, c));
    p.series.push_back(s);
    against.panels.push_back(p);
  }
  return against;
}

}  // namespace

void evaluate_family(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  const FamilyOptions o = family_options(check);
  std::vector<std::string> legends;
  std::vector<double> values;
  for (const RunData& r : runs) {
    values.push_back(parameter_of(r, o.parameter));
    legends.push_back(symbol_of(o.parameter) + " = " + fmt(values.back(), 4));
  }
  set_family_metrics(check, o, runs, result);
  result.tables.push_back(finals_table(check, o, runs, values));
  result.figures.push_back(histories_figure(check, o, runs, legends));
  result.figures.push_back(traces_figure(check, o, runs, legends, result));
  result.figures.push_back(finals_figure(check, o, runs, values));
}

}  // namespace bendcap::validation
