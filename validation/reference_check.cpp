// A run against a digitized published curve (data/reference/): the largest distance, over the
// curve's points up to x_max, from the run's column interpolated at the point's abscissa.

#include <algorithm>
#include <cmath>
#include <numeric>

#include "validation/checks.hpp"

namespace bendcap::validation {

void evaluate_reference(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  const std::string file = check.text("reference");
  const std::string column = check.text("column", "D_xy");
  const double x_max = check.number("x_max", 1e300);
  const Table ref = read_csv(check.data_dir / "reference" / file);
  if (ref.header.size() < 2) throw std::runtime_error(file + ": expected two columns (x, y)");
  // The digitized files are unsorted: sort the points by abscissa.
  const auto& rx = ref.column(ref.header[0]);
  const auto& ry = ref.column(ref.header[1]);
  std::vector<size_t> order(rx.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return rx[i] < rx[j]; });
  Series published{"digitized: " + file, {}, {}, "o", 9};
  for (size_t i : order) published.x.push_back(rx[i]), published.y.push_back(ry[i]);
  std::string source = ref.comments.empty() ? file : ref.comments.front();

  TextTable table;
  table.caption = "Largest |" + column + " - published| over the digitized points with t <= " + fmt(x_max, 3) +
                  "; source:" + source;
  table.header = {"run", "resolution", "points compared", "max abs. diff", "at t"};
  Figure fig;
  fig.file = check.name + "_reference.png";
  fig.caption = column + "(t) against the published curve (" + file + ")";
  Panel p;
  p.title = column + "(kt), compared at the digitized points with kt <= " + fmt(x_max, 3);
  p.xlabel = "kt";
  p.ylabel = column + " = (A - B)/(A + B), z = 0 trace";
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunData& r = runs[i];
    const auto& t = r.series.column("t");
    const auto& y = r.series.column(column);
    double worst = 0, worst_at = 0;
    int n = 0;
    const double limit = std::min(x_max, r.t_end());
    for (size_t j = 0; j < published.x.size(); ++j) {
      if (published.x[j] > limit) continue;
      const double d = std::abs(interpolate(t, y, published.x[j]) - published.y[j]);
      if (d > worst) worst = d, worst_at = published.x[j];
      ++n;
    }
    if (n == 0) throw std::runtime_error("no digitized point within the run's time span");
    if (r.t_end() < x_max) result.notes.push_back(check.runs[i].label + " ends at t = " + fmt(r.t_end()) + " < x_max");
    set_metric(check, result, "max_abs_diff", check.runs[i].label, worst);
    table.rows.push_back({check.runs[i].label, r.resolution(), std::to_string(n), fmt(worst, 3), fmt(worst_at, 3)});
    p.series.push_back({"bendcap " + r.resolution(), t, y, "-", static_cast<int>(i)});
  }
  p.series.push_back(published);
  fig.panels.push_back(p);
  result.tables.push_back(table);
  result.figures.push_back(fig);
}

}  // namespace bendcap::validation
