// Distributions along the z = 0 trace at the end of each run (the paper's figure 5: tensions and
// transverse shear against the polar angle): `columns` of the snapshot snapshots/<prefix><T>.csv
// (default prefix "loads_z0_t", threed/plane_loads.hpp) against its column `x` (default "theta").
//
// Metrics, per run:
//   log_magnitude_ratio  |log10(max |c_a| / max |c_b|)| for `ratio` = [c_a, c_b]: whether two
//                        quantities are of comparable size
//   min_near_tip         the least value of the first column within `tip_window` degrees (default
//                        30) of the tips, the polar angles theta_xy and theta_xy + 180 of the
//                        trace's longest radius at the run's end: <= 0 where the membrane is
//                        compressed at the point of maximum elongation

#include <algorithm>
#include <cmath>
#include <limits>

#include "validation/checks.hpp"

namespace bendcap::validation {
namespace {

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

/// The angular distance between two polar angles [degrees], in [0, 180].
double angular_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

}  // namespace

void evaluate_profile(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  const std::vector<std::string> columns = check.texts("columns");
  if (columns.empty()) throw std::runtime_error("a profile check needs columns = [\"tau_xy\", ...]");
  const std::string prefix = check.text("prefix", "loads_z0_t");
  const std::string x_column = check.text("x", "theta");
  const std::vector<std::string> ratio = check.texts("ratio");
  if (!ratio.empty() && ratio.size() != 2) throw std::runtime_error("profile check: ratio names two columns");

  TextTable extremes;
  extremes.caption = "Extremes along the trace at the end of each run";
  extremes.header = {"run", "t"};
  for (const std::string& c : columns) extremes.header.insert(extremes.header.end(), {"min " + c, "max " + c});

  Figure figure;
  figure.file = check.name + "_profiles.png";
  figure.caption = "Along the z = 0 trace against the polar angle, at the end of each run";
  for (size_t i = 0; i < runs.size(); ++i) {
    const double t_end = runs[i].t_end();
    const auto snapshot = runs[i].snapshot_near(prefix, t_end);
    if (!snapshot)
      throw std::runtime_error("run " + check.runs[i].label + ": no snapshots/" + prefix + "*.csv at its end (t = " +
                               fmt(t_end, 4) + "; add it to output.snapshots)");
    const Table table = read_csv(snapshot->first);
    const std::vector<double>& theta = table.column(x_column);
    Panel p;
    p.title = check.runs[i].label + ", t = " + fmt(snapshot->second, 4);
    p.xlabel = x_column == "theta" ? "polar angle  [degrees]" : x_column;
    p.ylabel = "reduced value";
    std::vector<std::string> row = {check.runs[i].label, fmt(snapshot->second, 4)};
    for (size_t k = 0; k < columns.size(); ++k) {
      const std::vector<double>& c = table.column(columns[k]);
      p.series.push_back({columns[k], theta, c, k == 0 ? "-" : k == 1 ? "--" : ":", static_cast<int>(k)});
      row.push_back(fmt(*std::min_element(c.begin(), c.end()), 4));
      row.push_back(fmt(*std::max_element(c.begin(), c.end()), 4));
    }
    extremes.rows.push_back(row);
    figure.panels.push_back(p);

    if (!ratio.empty())
      set_metric(check, result, "log_magnitude_ratio", check.runs[i].label,
                 std::abs(std::log10(max_abs(table.column(ratio[0])) / max_abs(table.column(ratio[1])))));
    const std::vector<double>& first = table.column(columns.front());
    const double tip = runs[i].series.column("theta_xy").back(), window = check.number("tip_window", 30.0);
    double near_tip = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < theta.size(); ++k)
      if (std::min(angular_distance(theta[k], tip), angular_distance(theta[k], tip + 180.0)) <= window)
        near_tip = std::min(near_tip, first[k]);
    set_metric(check, result, "min_near_tip", check.runs[i].label, near_tip);
  }
  result.tables.push_back(extremes);
  result.figures.push_back(figure);
}

}  // namespace bendcap::validation
