#include "validation/checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bendcap::validation {

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? "n/a" : (v > 0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string verdict_of(double value, double tolerance) {
  if (!std::isfinite(value)) return "error";
  return value <= tolerance ? "pass" : "FAIL";
}

bool CheckResult::failed() const {
  if (!error.empty()) return true;
  return std::any_of(metrics.begin(), metrics.end(), [](const MetricResult& m) { return m.failed(); });
}

void set_metric(const Check& check, CheckResult& result, const std::string& name, const std::string& label,
                double value) {
  const std::string& last = check.runs.back().label;
  for (size_t i = 0; i < check.metrics.size(); ++i) {
    const MetricSpec& s = check.metrics[i];
    const std::string& about = s.run.empty() ? last : s.run;
    if (s.name == name && about == label) result.metrics[i].value = value;
  }
}

Panel history_panel(const std::string& quantity, const LoadedRuns& runs, const std::vector<std::string>& labels,
                    const std::string& time_unit) {
  Panel p;
  p.title = quantity + "(t)";
  p.xlabel = "t  [" + time_unit + "]";
  const std::string what = quantity == "a"   ? "a: half extent along x  [a_eq]"
                           : quantity == "b" ? "b: max distance from x-axis  [a_eq]"
                           : quantity == "D" ? "D = |a - b| / (a + b)"
                                             : quantity;
  p.ylabel = what;
  const char* styles[] = {"-", "--", "-.", ":"};
  for (size_t i = 0; i < runs.size(); ++i) {
    Series s;
    s.label = labels[i];
    s.x = runs[i].series.column("t");
    s.y = runs[i].series.column(quantity);
    s.style = styles[i % 4];
    s.color = static_cast<int>(i);
    p.series.push_back(std::move(s));
  }
  return p;
}

namespace {

// Metrics every kind offers: volume conservation and the final D.
void common_metrics(const Check& check, const LoadedRuns& runs, CheckResult& result) {
  for (size_t i = 0; i < runs.size(); ++i) {
    set_metric(check, result, "max_volume_change", check.runs[i].label, runs[i].max_volume_change);
    const auto& D = runs[i].series.column("D");
    if (!D.empty()) set_metric(check, result, "final_D", check.runs[i].label, D.back());
  }
}

}  // namespace

CheckResult evaluate_check(const Check& check, const EvalContext& ctx) {
  CheckResult result;
  result.name = check.name;
  result.suite = check.suite;
  result.kind = check.kind;
  result.title = check.title;
  result.description = check.description;
  for (const MetricSpec& s : check.metrics) {
    MetricResult m;
    m.name = s.name;
    m.run = s.run.empty() ? check.runs.back().label : s.run;
    m.value = std::numeric_limits<double>::quiet_NaN();
    m.tolerance = s.tolerance;
    m.reason = s.reason;
    result.metrics.push_back(m);
  }
  LoadedRuns runs;
  for (const RunSpec& spec : check.runs) {
    const RunOutcome& o = ctx.outcomes->at(spec.key());
    RunRecord rec{spec.label, "", o.command, o.dir.string(), "", o.exit_code, o.wall_seconds, o.cpu_seconds};
    if (o.exit_code != 0) {
      result.error += "run " + spec.label + " failed (exit code " + std::to_string(o.exit_code) + "):\n" + o.log_tail;
    } else {
      try {
        runs.push_back(load_run(o.dir, spec.solver));
        rec.resolution = runs.back().resolution();
        rec.version = runs.back().version;
      } catch (const std::exception& e) {
        result.error += "run " + spec.label + ": " + e.what() + "\n";
      }
    }
    result.runs.push_back(rec);
  }
  if (result.error.empty()) {
    try {
      common_metrics(check, runs, result);
      if (check.kind == "pair") evaluate_pair(check, runs, result);
      else if (check.kind == "rate") evaluate_rate(check, runs, result);
      else if (check.kind == "steady") evaluate_steady(check, runs, result);
      else if (check.kind == "reference") evaluate_reference(check, runs, result);
      else if (check.kind == "golden") evaluate_golden(check, runs, ctx, result);
      else if (check.kind == "family") evaluate_family(check, runs, result);
      else if (check.kind == "profile") evaluate_profile(check, runs, result);
    } catch (const std::exception& e) {
      result.error = std::string("evaluation failed: ") + e.what();
    }
  }
  for (MetricResult& m : result.metrics) {
    if (m.verdict == "regenerated") continue;
    m.verdict = verdict_of(m.value, m.tolerance);
    if (result.error.empty() && std::isnan(m.value))
      result.notes.push_back("metric " + m.name + " (run " + m.run + ") was not computed: kind " + check.kind +
                             " does not produce it for that run (see validation/checks.hpp)");
  }
  return result;
}

}  // namespace bendcap::validation
