#pragma once
// What evaluating one check yields: its metrics with verdicts, tables and figures for the
// report, and the runs it used. Figures are data (series of points); the plotting script
// (validation/scripts/plot_figures.py) draws them.

#include <string>
#include <vector>

#include "validation/run_pool.hpp"
#include "validation/suite.hpp"

namespace bendcap::validation {

/// One metric's value against its tolerance.
struct MetricResult {
  std::string name;
  std::string run;            ///< the run label it concerns
  double value = 0;
  double tolerance = 0;
  std::string reason;
  std::string verdict;        ///< "pass", "FAIL", "regenerated" (golden), "error" (not computable)
  bool failed() const { return verdict == "FAIL" || verdict == "error"; }
};

/// A table for the report (already formatted cells).
struct TextTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// A curve: style is a matplotlib format ("-", "--", "o", ":").
struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "-";
  int color = -1;             ///< index into the colour cycle (-1: next)
};

struct Panel {
  std::string title, xlabel, ylabel;
  bool log_y = false;
  bool equal_aspect = false;
  bool integer_x = false;     ///< integer ticks on x (levels)
  std::vector<Series> series;
};

struct Figure {
  std::string file;           ///< PNG name, relative to OUT/figures
  std::string caption;
  std::vector<Panel> panels;
};

/// A run as the report lists it.
struct RunRecord {
  std::string label, resolution, command, dir, version;
  int exit_code = 0;
  double wall_seconds = 0;
  double cpu_seconds = 0;
};

struct CheckResult {
  std::string name, suite, kind, title, description;
  std::vector<MetricResult> metrics;
  std::vector<TextTable> tables;
  std::vector<Figure> figures;
  std::vector<std::string> notes;
  std::vector<RunRecord> runs;
  std::string error;          ///< set when a run failed or its output could not be read
  bool failed() const;
};

/// Formats a number for tables: 6 significant digits.
std::string fmt(double v, int digits = 6);

/// The verdict of value against tolerance (value <= tolerance passes; NaN is an error).
std::string verdict_of(double value, double tolerance);

}  // namespace bendcap::validation
