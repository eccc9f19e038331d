#pragma once
// What a finished solver run left in its output directory, read back for the checks:
// timeseries.csv (columns by name), the shape snapshots (axisym: snapshots/meridian_tT.csv with
// columns x, sigma; 3D: snapshots/trace_z0_tT.csv with columns x, y), the resolved config.toml
// and a few fields of summary.json.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "common/parameters.hpp"

namespace bendcap::validation {

/// A CSV table: columns by header name. Lines starting with '#' are comments.
struct Table {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
  std::vector<std::string> comments;    ///< the '#' lines, without the '#'
  const std::vector<double>& column(const std::string& name) const;   ///< throws naming the column
  bool has(const std::string& name) const { return columns.count(name) > 0; }
  size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
};

/// Reads a CSV file with a header line (numbers only below it). Throws std::runtime_error.
Table read_csv(const std::filesystem::path& file);

/// A closed outline in the (x, y)-plane: the 3D z = 0 trace, or the axisym meridian mirrored
/// about the x-axis (sigma, then -sigma back), so that both draw the same curve.
struct Outline {
  double t = 0;
  std::vector<double> x, y;
};

/// One run's results.
struct RunData {
  std::filesystem::path dir;
  std::string solver;                   ///< "axisym" or "3d"
  Table series;                         ///< timeseries.csv
  toml::table config;                   ///< config.toml, the resolved configuration, as a table
  RunParams params;                     ///< the same, read by the solver's own parser (solver_configs.hpp)
  int mesh_resolution = 0;              ///< axisym: discretization.elements; 3D: discretization.level
  std::string version;                  ///< from summary.json
  std::string status;                   ///< from summary.json: complete, failed, interrupted, running
  double solver_wall_seconds = 0;       ///< from summary.json
  double max_volume_change = 0;         ///< from summary.json

  /// The snapshot written nearest to time t (within 0.006), if any.
  std::optional<Outline> outline_at(double t) const;
  /// snapshots/<prefix><T>.csv with T nearest to t (within 0.006), and T, if any.
  std::optional<std::pair<std::filesystem::path, double>> snapshot_near(const std::string& prefix, double t) const;
  /// config value section.key as a number, else fallback (for keys a suite names; the solvers'
  /// own fields are in `params`).
  double param(const std::string& section, const std::string& key, double fallback) const;
  /// "axisym, 48 elements" or "3D, level 2": for legends.
  std::string resolution() const;
  double t_end() const;                 ///< the last time in timeseries.csv
};

/// Loads a run directory. Throws std::runtime_error naming the missing or malformed file.
RunData load_run(const std::filesystem::path& dir, const std::string& solver);

/// Whether a timeseries column is 0 until it is measured: the tank-treading frequencies
/// (docs/outputs.md).
bool zero_until_measured(const std::string& column);

/// The mean of column c of r's timeseries over t in [t1 - window, t1] (trapezoidal in t). A column
/// that is 0 until measured is averaged over the part of the window after its last 0 (NaN when
/// it is not measured at t1).
double window_mean(const RunData& r, const std::string& c, double window, double t1);

/// Linear interpolation of column y against column x at xq (clamped to the ends).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq);

}  // namespace bendcap::validation
