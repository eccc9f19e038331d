// results.json and figures/figures.json, and drawing the figures through python3 + matplotlib.

#include <nlohmann/json.hpp>

#include "common/output.hpp"
#include "validation/report.hpp"
#include "validation/run_pool.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;
namespace {

Json metric_json(const MetricResult& m) {
  return {{"name", m.name},       {"run", m.run},         {"value", m.value},
          {"tolerance", m.tolerance}, {"verdict", m.verdict}, {"reason", m.reason}};
}

Json run_json(const RunRecord& r) {
  return {{"label", r.label},     {"resolution", r.resolution}, {"command", r.command},
          {"dir", r.dir},         {"version", r.version},       {"exit_code", r.exit_code},
          {"wall_seconds", r.wall_seconds}, {"cpu_seconds", r.cpu_seconds}};
}

Json check_json(const CheckResult& c) {
  Json j = {{"name", c.name}, {"suite", c.suite}, {"kind", c.kind}, {"title", c.title},
            {"verdict", c.failed() ? "FAIL" : "pass"}};
  if (!c.error.empty()) j["error"] = c.error;
  j["metrics"] = Json::array();
  for (const MetricResult& m : c.metrics) j["metrics"].push_back(metric_json(m));
  j["runs"] = Json::array();
  for (const RunRecord& r : c.runs) j["runs"].push_back(run_json(r));
  j["notes"] = c.notes;
  return j;
}

Json panel_json(const Panel& p) {
  Json j = {{"title", p.title},   {"xlabel", p.xlabel},           {"ylabel", p.ylabel},
            {"log_y", p.log_y},   {"equal_aspect", p.equal_aspect}, {"integer_x", p.integer_x},
            {"series", Json::array()}};
  for (const Series& s : p.series)
    j["series"].push_back({{"label", s.label}, {"style", s.style}, {"color", s.color}, {"x", s.x}, {"y", s.y}});
  return j;
}

}  // namespace

void write_results_json(const fs::path& file, const ReportInfo& info, const std::vector<CheckResult>& results) {
  int failed = 0;
  for (const CheckResult& c : results) failed += c.failed() ? 1 : 0;
  Json j = {{"version", info.provenance.version},
            {"command", info.command},
            {"suites", info.selectors},
            {"started_utc", info.started_utc},
            {"jobs", info.jobs},
            {"provenance", provenance_json(info.provenance)},
            {"wall_seconds", info.wall_seconds},
            {"checks_total", results.size()},
            {"checks_failed", failed},
            {"verdict", failed ? "FAIL" : "pass"},
            {"checks", Json::array()}};
  for (const CheckResult& c : results) j["checks"].push_back(check_json(c));
  write_file_atomic(file, json_text(j) + "\n");
}

void write_figure_data(const fs::path& file, const std::vector<Figure>& figures) {
  Json list = Json::array();
  for (const Figure& f : figures) {
    Json panels = Json::array();
    for (const Panel& p : f.panels) panels.push_back(panel_json(p));
    list.push_back({{"file", f.file}, {"caption", f.caption}, {"panels", std::move(panels)}});
  }
  fs::create_directories(file.parent_path());
  write_file_atomic(file, json_text(list, -1) + "\n");  // one line: the series are long
}

void write_figure_data(const fs::path& file, const std::vector<CheckResult>& results) {
  std::vector<Figure> figures;
  for (const CheckResult& c : results) figures.insert(figures.end(), c.figures.begin(), c.figures.end());
  write_figure_data(file, figures);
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
