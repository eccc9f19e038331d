#include "validation/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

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

std::string RunData::param_text(const std::string& section, const std::string& key) const {
  if (const auto s = config[section][key].value<std::string>()) return *s;
  if (const auto v = config[section][key].value<double>()) {
    std::ostringstream os;
    os << *v;
    return os.str();
  }
  return "";
}

std::string RunData::resolution() const {
  if (solver == "axisym") return "axisym, " + param_text("discretization", "elements") + " elements";
  return "3D, level " + param_text("discretization", "level");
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

// The first top-level-looking "key": value in a JSON text (the summary's keys are unique enough).
std::string json_field(const std::string& text, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*(\"([^\"]*)\"|[-+0-9.eE]+|null)");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return "";
  return m[2].matched ? m[2].str() : m[1].str();
}

}  // namespace

RunData load_run(const fs::path& dir, const std::string& solver) {
  RunData r;
  r.dir = dir;
  r.solver = solver;
  r.series = read_csv(dir / "timeseries.csv");
  try {
    r.config = toml::parse_file((dir / "config.toml").string());
  } catch (const toml::parse_error& e) {
    throw std::runtime_error((dir / "config.toml").string() + ": " + std::string(e.description()));
  }
  const std::string summary = read_all(dir / "summary.json");
  r.version = json_field(summary, "version");
  r.solver_wall_seconds = std::strtod(json_field(summary, "wall_seconds").c_str(), nullptr);
  r.max_volume_change = std::strtod(json_field(summary, "max_volume_change").c_str(), nullptr);
  return r;
}

}  // namespace bendcap::validation
