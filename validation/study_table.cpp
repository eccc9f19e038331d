#include "validation/study_table.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/output.hpp"
#include "validation/run_data.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

StudyRow collect_run(const Study& study, const StudyRun& run, const fs::path& dir) {
  StudyRow row{run.name, run.values, "not run", kNaN, std::vector<double>(study.columns.size(), kNaN), kNaN, kNaN, kNaN, {}};
  if (!fs::is_regular_file(dir / "summary.json")) return row;
  try {
    const RunData data = load_run(dir, run.spec.solver);
    row.status = data.status;
    row.max_volume_change = data.max_volume_change;
    row.wall_seconds = data.solver_wall_seconds;
    if (data.series.rows() == 0) {
      row.problem = "no rows in timeseries.csv yet";
      return row;
    }
    row.t = data.t_end();
    for (size_t c = 0; c < study.columns.size(); ++c) row.finals[c] = window_mean(data, study.columns[c], study.window, row.t);
    const auto& t = data.series.column("t");
    const auto& first = data.series.column(study.columns.front());
    row.drift = std::abs(interpolate(t, first, row.t) - interpolate(t, first, row.t - study.window));
  } catch (const std::exception& e) {
    row.status = "unreadable";
    row.problem = e.what();
  }
  return row;
}

/// The value as a JSON number when it reads as one, else as a string.
Json parameter_json(const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (!value.empty() && end == value.c_str() + value.size()) return v;
  return value;
}

Json number_json(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// The header of study.csv and of the report's table.
std::vector<std::string> table_header(const Study& study) {
  std::vector<std::string> header{"run"};
  for (const StudyParameter& p : study.parameters) header.push_back(p.name);
  header.insert(header.end(), {"status", "t"});
  header.insert(header.end(), study.columns.begin(), study.columns.end());
  header.insert(header.end(), {study.columns.front() + "_drift", "max_volume_change", "wall_seconds"});
  return header;
}

std::vector<std::string> table_row(const StudyRow& r, const std::function<std::string(double)>& number) {
  std::vector<std::string> cells{r.name};
  cells.insert(cells.end(), r.values.begin(), r.values.end());
  cells.insert(cells.end(), {r.status, number(r.t)});
  for (double v : r.finals) cells.push_back(number(v));
  cells.insert(cells.end(), {number(r.drift), number(r.max_volume_change), number(r.wall_seconds)});
  return cells;
}

bool is_number(const std::string& s) { return parameter_json(s).is_number(); }

/// The collected columns against parameter p: one curve per combination of the others.
Figure figure_against(const Study& study, const std::vector<StudyRow>& rows, size_t p) {
  Figure f;
  const std::string& name = study.parameters[p].name;
  f.file = study.name + "_" + std::to_string(p) + ".png";
  f.caption = "Means over the last " + fmt(study.window, 3) + " of time against " + name;
  for (size_t c = 0; c < study.columns.size(); ++c) {
    Panel panel{study.columns[c] + " against " + name, name, study.columns[c], false, false, false, {}};
    std::map<std::string, size_t> curve_of;  // the other parameters' values -> index of the curve
    for (const StudyRow& r : rows) {
      if (!r.has_values() || !std::isfinite(r.finals[c])) continue;
      std::string others;
      for (size_t q = 0; q < r.values.size(); ++q)
        if (q != p) others += (others.empty() ? "" : ", ") + study.parameters[q].name + " = " + r.values[q];
      const auto [it, added] = curve_of.emplace(others, panel.series.size());
      if (added) panel.series.push_back({others.empty() ? study.columns[c] : others, {}, {}, "o-", int(it->second)});
      panel.series[it->second].x.push_back(std::strtod(r.values[p].c_str(), nullptr));
      panel.series[it->second].y.push_back(r.finals[c]);
    }
    f.panels.push_back(std::move(panel));
  }
  return f;
}

}  // namespace

std::vector<StudyRow> collect_study(const Study& study, const fs::path& runs_dir) {
  std::vector<StudyRow> rows;
  for (const StudyRun& run : study.runs) rows.push_back(collect_run(study, run, runs_dir / run.name));
  return rows;
}

void write_study_csv(const fs::path& file, const Study& study, const std::vector<StudyRow>& rows) {
  std::ostringstream os;
  const auto line = [&os](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) os << (i ? "," : "") << cells[i];
    os << "\n";
  };
  line(table_header(study));
  for (const StudyRow& r : rows) line(table_row(r, [](double v) { return std::isfinite(v) ? csv_number(v) : std::string(); }));
  write_file_atomic(file, os.str());
}

void write_study_json(const fs::path& file, const Study& study, const std::vector<StudyRow>& rows, const ReportInfo& info) {
  Json parameters = Json::array();
  for (const StudyParameter& p : study.parameters) {
    Json values = Json::array();
    for (const std::string& v : p.values) values.push_back(parameter_json(v));
    parameters.push_back({{"name", p.name}, {"values", values}});
  }
  Json runs = Json::array();
  for (size_t i = 0; i < rows.size(); ++i) {
    const StudyRow& r = rows[i];
    Json values = Json::object(), collected = Json::object();
    for (size_t q = 0; q < r.values.size(); ++q) values[study.parameters[q].name] = parameter_json(r.values[q]);
    for (size_t c = 0; c < study.columns.size(); ++c) collected[study.columns[c]] = number_json(r.finals[c]);
    Json run = {{"name", r.name}, {"parameters", values}, {"status", r.status}, {"t", number_json(r.t)},
                {"values", collected}, {"drift", number_json(r.drift)},
                {"max_volume_change", number_json(r.max_volume_change)}, {"wall_seconds", number_json(r.wall_seconds)},
                {"sets", study.runs[i].spec.sets}};
    if (!r.problem.empty()) run["problem"] = r.problem;
    runs.push_back(std::move(run));
  }
  const Json j = {{"study", study.name},       {"title", study.title},
                  {"file", study.file.string()}, {"command", info.command},
                  {"version", info.provenance.version}, {"provenance", provenance_json(info.provenance)},
                  {"columns", study.columns},  {"window", study.window},
                  {"parameters", parameters},  {"runs", runs}};
  write_file_atomic(file, json_text(j) + "\n");
}

std::vector<Figure> study_figures(const Study& study, const std::vector<StudyRow>& rows) {
  std::vector<Figure> figures;
  for (size_t p = 0; p < study.parameters.size(); ++p) {
    const std::vector<std::string>& values = study.parameters[p].values;
    if (std::all_of(values.begin(), values.end(), is_number)) figures.push_back(figure_against(study, rows, p));
  }
  return figures;
}

void write_study_markdown(const fs::path& file, const Study& study, const std::vector<StudyRow>& rows,
                          const ReportInfo& info, const std::vector<Figure>& figures, const std::string& figure_problem) {
  std::map<std::string, int> by_status;
  for (const StudyRow& r : rows) ++by_status[r.status];
  std::string counts;
  for (const auto& [status, n] : by_status) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  std::ostringstream os;
  os << "# Study " << study.name << ": " << study.title << "\n\n**" << rows.size() << " runs: " << counts << "**\n\n"
     << "- study file: " << study.file.string() << " (base case " << study.runs.front().spec.case_file.string()
     << ", solver " << study.runs.front().spec.solver << ")\n- version: " << info.provenance.version
     << "\n- command: `" << info.command << "`\n- started: " << info.started_utc << " on " << info.provenance.host
     << "\n- build: " << build_line(info.provenance) << "\n\n";
  if (!figure_problem.empty()) os << "> " << md_cell(figure_problem) << "\n\n";
  os << "## Runs\n\nThe columns are means over the last " << fmt(study.window, 3) << " of each run's time, "
     << study.columns.front() << "_drift how far the first moved over it (stationary when small); the same in "
     << "study.csv and study.json. Each run's folder is runs/NAME.\n\n";
  std::vector<std::vector<std::string>> cells;
  for (const StudyRow& r : rows) cells.push_back(table_row(r, [](double v) { return std::isfinite(v) ? fmt(v, 5) : std::string("-"); }));
  md_table(os, table_header(study), cells);
  for (const StudyRow& r : rows)
    if (!r.problem.empty()) os << "- " << r.name << ": " << md_cell(r.problem) << "\n";
  if (figure_problem.empty()) {
    os << "\n## Figures\n\n";
    for (const Figure& f : figures) os << "![" << f.caption << "](figures/" << f.file << ")\n\n" << f.caption << "\n\n";
  }
  write_file_atomic(file, os.str());
}

}  // namespace bendcap::validation
