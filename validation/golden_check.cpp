// Regression against golden results: data/golden/NAME.csv holds chosen columns of a run's
// timeseries.csv at a coarse cadence, with a header recording the command, version and date that
// made it. The check reports the largest drift of the current run from it.
// `bendcap-validate --suite SUITE --regenerate-golden` rewrites the files deliberately.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "common/output.hpp"
#include "validation/checks.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> golden_columns(const Check& check) {
  std::vector<std::string> cols;
  if (const toml::array* a = check.options["columns"].as_array())
    for (const toml::node& n : *a) cols.push_back(n.value_or(std::string()));
  if (cols.empty()) cols = {"volume", "a", "b", "D"};
  return cols;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

// " (git abc1234)" of the source tree, or "" when git is not available.
std::string git_commit(const fs::path& root) {
  const std::string cmd = "git -C '" + root.string() + "' rev-parse --short HEAD 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[64];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "" : " (git " + out + ")";
}

// The solver command with paths relative to the repository (data/..).
std::string portable_command(const Check& check, const RunSpec& spec) {
  const fs::path root = check.data_dir.parent_path();
  std::string cmd = std::string("build/bin/") + (spec.solver == "axisym" ? "bendcap-axisym" : "bendcap-3d") + " " +
                    fs::relative(spec.case_file, root).string();
  for (const std::string& s : spec.sets) cmd += " --set '" + s + "'";
  return cmd + " --out DIR --quiet";
}

void write_golden(const fs::path& file, const Check& check, const RunData& run, const std::vector<std::string>& cols,
                  double every, const EvalContext& ctx) {
  std::string text = "# golden result of check " + check.name + " (suite " + check.suite + ")\n";
  text += "# command: " + portable_command(check, check.runs.front()) + "\n";
  text += "# version: " + run.version + git_commit(check.data_dir.parent_path()) + "\n";
  text += "# date: " + utc_now() + "\n";
  text += "# made by: " + ctx.harness_command + "\n";
  text += "# regenerate: build/bin/bendcap-validate --suite " + check.suite + " --regenerate-golden\n";
  text += "t";
  for (const std::string& c : cols) text += "," + c;
  text += "\n";
  const auto& t = run.series.column("t");
  double next = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < next - 1e-9 && i + 1 != t.size()) continue;
    text += csv_number(t[i]);
    for (const std::string& c : cols) text += "," + csv_number(run.series.column(c)[i]);
    text += "\n";
    next = t[i] + every;
  }
  fs::create_directories(file.parent_path());
  write_file_atomic(file, text);
}

}  // namespace

void evaluate_golden(const Check& check, const LoadedRuns& runs, const EvalContext& ctx, CheckResult& result) {
  const RunData& run = runs.front();
  const std::vector<std::string> cols = golden_columns(check);
  const fs::path file = check.data_dir / "golden" / check.text("golden", check.name + ".csv");
  if (ctx.regenerate_golden) {
    write_golden(file, check, run, cols, check.number("every", 0.05), ctx);
    result.notes.push_back("regenerated " + file.string());
    for (MetricResult& m : result.metrics) m.verdict = "regenerated", m.value = 0;
  }
  if (!fs::is_regular_file(file))
    throw std::runtime_error("no golden file " + file.string() + " (make it with --regenerate-golden)");
  const Table golden = read_csv(file);
  for (const std::string& line : golden.comments) result.notes.push_back("golden file header:" + line);
  const auto& tg = golden.column("t");
  TextTable table;
  table.caption = "Largest drift from " + fs::relative(file, check.data_dir.parent_path()).string() + " over its " +
                  std::to_string(tg.size()) + " rows";
  table.header = {"column", "max abs. drift", "at t", "golden value there", "current value there"};
  double worst_all = 0;
  for (const std::string& c : cols) {
    const auto& yg = golden.column(c);
    double worst = -1, worst_t = 0, g = 0, now = 0;
    for (size_t i = 0; i < tg.size(); ++i) {
      const double v = interpolate(run.series.column("t"), run.series.column(c), tg[i]);
      if (std::abs(v - yg[i]) > worst) worst = std::abs(v - yg[i]), worst_t = tg[i], g = yg[i], now = v;
    }
    if (tg.back() > run.t_end() + 1e-9) throw std::runtime_error("the run ends before the golden file does");
    worst_all = std::max(worst_all, worst);
    table.rows.push_back({c, fmt(worst, 3), fmt(worst_t, 4), fmt(g, 10), fmt(now, 10)});
  }
  if (!ctx.regenerate_golden) set_metric(check, result, "max_abs_drift", check.runs.front().label, worst_all);
  result.tables.push_back(table);
  Figure fig;
  fig.file = check.name + "_golden.png";
  fig.caption = "Current run (lines) and golden values (markers)";
  for (const std::string& c : {std::string("a"), std::string("b"), std::string("D")}) {
    if (std::find(cols.begin(), cols.end(), c) == cols.end()) continue;
    Panel p = history_panel(c, {run}, {run.resolution() + ", current"}, check.text("time_unit", "μ a_eq³ / κ_B"));
    p.series.push_back({"golden", tg, golden.column(c), "o", 9});
    fig.panels.push_back(p);
  }
  if (!fig.panels.empty()) result.figures.push_back(fig);
}

}  // namespace bendcap::validation
