#include "validation/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/config.hpp"
#include "validation/solver_configs.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;

const std::vector<double>& Table::column(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end()) throw std::runtime_error("no column \"" + name + "\" in the table");
  return it->second;
}

Table read_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.comments.push_back(line.substr(1));
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) {
      cell.erase(0, cell.find_first_not_of(' '));
      cells.push_back(cell);
    }
    if (t.header.empty()) {
      t.header = cells;
      for (const std::string& h : cells) t.columns[h];
      continue;
    }
    if (cells.size() != t.header.size()) throw std::runtime_error(file.string() + ": a row with the wrong number of cells");
    for (size_t i = 0; i < cells.size(); ++i) t.columns[t.header[i]].push_back(std::strtod(cells[i].c_str(), nullptr));
  }
  if (t.header.empty()) throw std::runtime_error(file.string() + " is empty");
  return t;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (x.empty()) return std::nan("");
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin());
  const double w = (xq - x[i - 1]) / (x[i] - x[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

std::optional<std::pair<fs::path, double>> RunData::snapshot_near(const std::string& prefix, double t) const {
  std::optional<std::pair<fs::path, double>> best;
  double best_gap = 0.006;
  const fs::path snaps = dir / "snapshots";
  if (!fs::is_directory(snaps)) return std::nullopt;
  for (const auto& e : fs::directory_iterator(snaps)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with(prefix) || e.path().extension() != ".csv") continue;
    const double ts = std::strtod(name.substr(prefix.size()).c_str(), nullptr);
    if (std::abs(ts - t) < best_gap) best_gap = std::abs(ts - t), best = {e.path(), ts};
  }
  return best;
}

std::optional<Outline> RunData::outline_at(double t) const {
  const auto snapshot = snapshot_near(solver == "axisym" ? "meridian_t" : "trace_z0_t", t);
  if (!snapshot) return std::nullopt;
  const Table s = read_csv(snapshot->first);
  Outline o;
  o.t = snapshot->second;
  if (solver == "axisym") {  // pole to pole: upper half (x, sigma), then back along (x, -sigma)
    const auto& x = s.column("x");
    const auto& sigma = s.column("sigma");
    o.x = x, o.y = sigma;
    for (size_t i = x.size(); i-- > 0;) o.x.push_back(x[i]), o.y.push_back(-sigma[i]);
  } else {
    o.x = s.column("x"), o.y = s.column("y");
    if (!o.x.empty()) o.x.push_back(o.x.front()), o.y.push_back(o.y.front());  // close the trace
  }
  return o;
}

double RunData::param(const std::string& section, const std::string& key, double fallback) const {
  return config[section][key].value_or(fallback);
}

std::string RunData::resolution() const {
  if (solver == "axisym") return "axisym, " + std::to_string(mesh_resolution) + " elements";
  return "3D, level " + std::to_string(mesh_resolution);
}

double RunData::t_end() const {
  const auto& t = series.column("t");
  return t.empty() ? 0.0 : t.back();
}

namespace {

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The number at top-level `key` of a JSON object, NaN when absent or null (a summary of a run that
// failed before its end has no wall time).
double number_at(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

bool zero_until_measured(const std::string& column) { return column.starts_with("tt_frequency"); }

double window_mean(const RunData& r, const std::string& c, double window, double t1) {
  const auto& t = r.series.column("t");
  const auto& y = r.series.column(c);
  double t0 = t1 - window;
  if (zero_until_measured(c)) {  // from the first row after the last 0 at or before t1
    size_t last = t.size();    // the last row at or before t1
    while (last > 0 && t[last - 1] > t1) --last;
    size_t first = last;
    while (first > 0 && y[first - 1] > 0.0) --first;
    if (first == last) return std::numeric_limits<double>::quiet_NaN();  // not measured at t1
    t0 = std::max(t0, t[first]);
  }
  double integral = 0.0, length = 0.0;
  for (size_t k = 1; k < t.size(); ++k) {
    if (t[k] <= t0) continue;
    const double a = std::max(t[k - 1], t0), b = std::min(t[k], t1);
    if (b <= a) break;
    integral += 0.5 * (interpolate(t, y, a) + interpolate(t, y, b)) * (b - a);
    length += b - a;
  }
  return length > 0.0 ? integral / length : interpolate(t, y, t1);
}

RunData load_run(const fs::path& dir, const std::string& solver) {
  RunData r;
  r.dir = dir;
  r.solver = solver;
  r.series = read_csv(dir / "timeseries.csv");
  const fs::path config_file = dir / "config.toml";
  const std::string config_text = read_all(config_file);
  try {
    r.config = toml::parse(config_text, config_file.string());
    const SolverConfig resolved = parse_run_config(solver_kind(solver), config_text, config_file.string());
    r.params = resolved.params;
    r.mesh_resolution = resolved.mesh_resolution;
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(config_file.string() + ": " + std::string(e.description()));
  } catch (const ConfigError& e) {
    throw std::runtime_error(e.what());
  }
  const fs::path summary_file = dir / "summary.json";
  Json summary;
  try {
    summary = Json::parse(read_all(summary_file));
  } catch (const Json::exception& e) {
    throw std::runtime_error(summary_file.string() + ": not JSON (" + e.what() + ")");
  }
  if (!summary.is_object()) throw std::runtime_error(summary_file.string() + ": not a JSON object");
  r.version = summary.value("version", "");
  r.status = summary.value("status", "");
  r.solver_wall_seconds = number_at(summary, "wall_seconds");
  r.max_volume_change = number_at(summary, "max_volume_change");
  return r;
}

}  // namespace bendcap::validation
