// results.json and figures/figures.json, and drawing the figures through python3 + matplotlib.


#include "common/output.hpp"
#include "validation/report.hpp"
#include "validation/run_pool.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;
namespace {

std::string array_of(const std::vector<std::string>& items) {
  std::string s = "[";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "]";
}

std::string numbers(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + json_number(v[i]);
  return s + "]";
}

std::string strings(const std::vector<std::string>& v) {
  std::vector<std::string> q;
  for (const std::string& s : v) q.push_back(json_string(s));
  return array_of(q);
}

std::string metric_json(const MetricResult& m) {
  JsonObject j;
  j.set("name", m.name).set("run", m.run).set("value", m.value).set("tolerance", m.tolerance);
  j.set("verdict", m.verdict).set("reason", m.reason);
  return j.dump(0);
}

std::string run_json(const RunRecord& r) {
  JsonObject j;
  j.set("label", r.label).set("resolution", r.resolution).set("command", r.command).set("dir", r.dir);
  j.set("version", r.version).set("exit_code", r.exit_code).set("wall_seconds", r.wall_seconds);
  j.set("cpu_seconds", r.cpu_seconds);
  return j.dump(0);
}

std::string check_json(const CheckResult& c) {
  JsonObject j;
  j.set("name", c.name).set("suite", c.suite).set("kind", c.kind).set("title", c.title);
  j.set("verdict", c.failed() ? "FAIL" : "pass");
  if (!c.error.empty()) j.set("error", c.error);
  std::vector<std::string> metrics, runs;
  for (const MetricResult& m : c.metrics) metrics.push_back(metric_json(m));
  for (const RunRecord& r : c.runs) runs.push_back(run_json(r));
  j.set_raw("metrics", array_of(metrics));
  j.set_raw("runs", array_of(runs));
  j.set_raw("notes", strings(c.notes));
  return j.dump(0);
}

}  // namespace

void write_results_json(const fs::path& file, const ReportInfo& info, const std::vector<CheckResult>& results) {
  JsonObject j;
  int failed = 0;
  for (const CheckResult& c : results) failed += c.failed() ? 1 : 0;
  j.set("version", info.provenance.version).set("command", info.command).set_raw("suites", strings(info.selectors));
  j.set("started_utc", info.started_utc).set("jobs", info.jobs).set("provenance", provenance_json(info.provenance));
  j.set("wall_seconds", info.wall_seconds);
  j.set("checks_total", static_cast<int>(results.size())).set("checks_failed", failed);
  j.set("verdict", failed ? "FAIL" : "pass");
  std::vector<std::string> checks;
  for (const CheckResult& c : results) checks.push_back(check_json(c));
  j.set_raw("checks", array_of(checks));
  write_file_atomic(file, j.dump(2) + "\n");
}

void write_figure_data(const fs::path& file, const std::vector<CheckResult>& results) {
  std::vector<std::string> figures;
  for (const CheckResult& c : results)
    for (const Figure& f : c.figures) {
      std::vector<std::string> panels;
      for (const Panel& p : f.panels) {
        std::vector<std::string> series;
        for (const Series& s : p.series) {
          JsonObject sj;
          sj.set("label", s.label).set("style", s.style).set("color", s.color);
          sj.set_raw("x", numbers(s.x)).set_raw("y", numbers(s.y));
          series.push_back(sj.dump(0));
        }
        JsonObject pj;
        pj.set("title", p.title).set("xlabel", p.xlabel).set("ylabel", p.ylabel);
        pj.set("log_y", p.log_y).set("equal_aspect", p.equal_aspect).set("integer_x", p.integer_x).set_raw("series", array_of(series));
        panels.push_back(pj.dump(0));
      }
      JsonObject fj;
      fj.set("file", f.file).set("caption", f.caption).set_raw("panels", array_of(panels));
      figures.push_back(fj.dump(0));
    }
  fs::create_directories(file.parent_path());
  write_file_atomic(file, array_of(figures) + "\n");
}

std::string render_figures(const std::string& python, const fs::path& script, const fs::path& figure_data) {
  if (!fs::is_regular_file(script)) return "plotting script " + script.string() + " not found";
  const LoggedRun run = run_logged({python, script.string(), figure_data.string()}, figure_data.parent_path() / "plot.log");
  if (run.exit_code != 0) {
    return "the figures could not be drawn (" + python + " " + script.filename().string() + ", exit code " +
           std::to_string(run.exit_code) + "): " + run.log_tail;
  }
  return "";
}

}  // namespace bendcap::validation
