// Paired comparison of two solvers on the same capsule (paper figure 2 and further pairs): the
// first run is the reference, every other run is compared with it at the check's times.

#include <algorithm>
#include <cmath>

#include "validation/checks.hpp"

namespace bendcap::validation {
namespace {

struct Discrepancy {
  double rel_a = 0, rel_b = 0, abs_D = 0;
};

double at(const RunData& r, const std::string& q, double t) { return interpolate(r.series.column("t"), r.series.column(q), t); }

// The figure times that every run reaches (a shortened development run drops the later ones).
std::vector<double> reached_times(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  std::vector<double> times = check.numbers("times");
  if (times.empty()) times = {0.25, 0.5, 0.75};
  double t_end = 1e300;
  for (const RunData& r : runs) t_end = std::min(t_end, r.t_end());
  std::vector<double> kept;
  for (double t : times)
    if (t <= t_end + 1e-9) kept.push_back(t);
  if (kept.size() < times.size())
    result.notes.push_back("the runs end at t = " + fmt(t_end) + ": later comparison times are left out");
  if (kept.empty()) throw std::runtime_error("no comparison time is reached by every run (t_end = " + fmt(t_end) + ")");
  return kept;
}

TextTable detail_table(const RunData& ref, const RunData& run, const std::vector<double>& times) {
  TextTable t;
  t.caption = "a, b, D of " + ref.resolution() + " and " + run.resolution() + " at the comparison times";
  const std::string minus = " (" + run.solver + " − " + ref.solver + ")";
  t.header = {"t", "a (" + ref.solver + ")", "a (" + run.solver + ")", "rel. diff a" + minus, "b (" + ref.solver + ")",
              "b (" + run.solver + ")", "rel. diff b" + minus, "D (" + ref.solver + ")", "D (" + run.solver + ")",
              "diff D" + minus};
  for (double tq : times) {
    const double a0 = at(ref, "a", tq), a1 = at(run, "a", tq), b0 = at(ref, "b", tq), b1 = at(run, "b", tq);
    const double D0 = at(ref, "D", tq), D1 = at(run, "D", tq);
    t.rows.push_back({fmt(tq, 4), fmt(a0), fmt(a1), fmt((a1 - a0) / a0, 3), fmt(b0), fmt(b1), fmt((b1 - b0) / b0, 3),
                      fmt(D0), fmt(D1), fmt(D1 - D0, 3)});
  }
  return t;
}

}  // namespace

void evaluate_pair(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  if (runs.size() < 2) throw std::runtime_error("a pair check needs a reference run and at least one more");
  const std::vector<double> times = reached_times(check, runs, result);
  const RunData& ref = runs.front();
  std::vector<Discrepancy> disc(runs.size());
  for (size_t i = 1; i < runs.size(); ++i) {
    for (double tq : times) {
      const double a0 = at(ref, "a", tq), b0 = at(ref, "b", tq);
      disc[i].rel_a = std::max(disc[i].rel_a, std::abs(at(runs[i], "a", tq) - a0) / a0);
      disc[i].rel_b = std::max(disc[i].rel_b, std::abs(at(runs[i], "b", tq) - b0) / b0);
      disc[i].abs_D = std::max(disc[i].abs_D, std::abs(at(runs[i], "D", tq) - at(ref, "D", tq)));
    }
    const std::string& label = check.runs[i].label;
    set_metric(check, result, "max_rel_diff_a", label, disc[i].rel_a);
    set_metric(check, result, "max_rel_diff_b", label, disc[i].rel_b);
    set_metric(check, result, "max_abs_diff_D", label, disc[i].abs_D);
    set_metric(check, result, "convergence_ratio_a", label, disc[i].rel_a / disc[1].rel_a);
    set_metric(check, result, "convergence_ratio_b", label, disc[i].rel_b / disc[1].rel_b);
  }

  result.tables.push_back(detail_table(ref, runs.back(), times));
  std::vector<std::string> legends;
  for (const RunData& r : runs) legends.push_back(r.resolution());
  if (runs.size() > 2) {
    TextTable study;
    study.caption = "Discrepancy from " + ref.resolution() + " (max over t = comparison times) against resolution";
    study.header = {"run", "resolution", "max rel. diff a", "max rel. diff b", "max abs. diff D", "CPU time [s]"};
    for (size_t i = 1; i < runs.size(); ++i)
      study.rows.push_back({check.runs[i].label, legends[i], fmt(disc[i].rel_a, 3), fmt(disc[i].rel_b, 3),
                            fmt(disc[i].abs_D, 3), fmt(result.runs[i].cpu_seconds, 4)});
    result.tables.push_back(study);
  }

  const std::string unit = check.text("time_unit", "μ a_eq³ / κ_B");
  Figure history;
  history.file = check.name + "_history.png";
  history.caption = "a(t), b(t), D(t) of both solvers overlaid (time in " + unit + ")";
  for (const char* q : {"a", "b", "D"}) history.panels.push_back(history_panel(q, runs, legends, unit));
  result.figures.push_back(history);

  Figure shapes;
  shapes.file = check.name + "_shapes.png";
  shapes.caption = "Shapes in the (x, y)-plane: axisym meridian mirrored about the x-axis, 3D z = 0 trace";
  const auto initial = ref.outline_at(0.0);
  for (double tq : times) {
    Panel p;
    p.title = "t = " + fmt(tq, 3);
    if (initial) p.series.push_back({"initial shape (t = 0)", initial->x, initial->y, ":", 7});
    p.xlabel = "x  [a_eq]";
    p.ylabel = "y  [a_eq]";
    p.equal_aspect = true;
    for (size_t i = 0; i < runs.size(); ++i) {
      const auto o = runs[i].outline_at(tq);
      if (!o) {
        result.notes.push_back(legends[i] + ": no snapshot at t = " + fmt(tq, 3) + " (set output.snapshots)");
        continue;
      }
      p.series.push_back({legends[i], o->x, o->y, i == 0 ? "-" : "--", static_cast<int>(i)});
    }
    shapes.panels.push_back(p);
  }
  result.figures.push_back(shapes);

  if (runs.size() > 2) {
    Figure study;
    study.file = check.name + "_levels.png";
    study.caption = "Discrepancy from " + ref.resolution() + " against the 3D subdivision level";
    Panel p;
    p.title = "max over the comparison times";
    p.xlabel = "3D level (8·4^level elements)";
    p.ylabel = "discrepancy";
    p.log_y = true;
    p.integer_x = true;
    Series sa{"max rel. diff a", {}, {}, "o-", 0}, sb{"max rel. diff b", {}, {}, "s-", 1}, sd{"max abs. diff D", {}, {}, "^-", 2};
    for (size_t i = 1; i < runs.size(); ++i) {
      const double level = runs[i].mesh_resolution;
      sa.x.push_back(level), sa.y.push_back(disc[i].rel_a);
      sb.x.push_back(level), sb.y.push_back(disc[i].rel_b);
      sd.x.push_back(level), sd.y.push_back(disc[i].abs_D);
    }
    p.series = {sa, sb, sd};
    study.panels.push_back(p);
    result.figures.push_back(study);
  }
}

}  // namespace bendcap::validation
