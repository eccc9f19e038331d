#pragma once
// What a study's runs left in OUT/runs/, collected into one table: OUT/study.csv and
// OUT/study.json (parameters, status, the collected columns' stationary values, the drift of
// the first, volume change, wall time per run), and OUT/report.md with the collected values
// against each swept parameter (figures/*.png drawn by validation/scripts/plot_figures.py).
// The table is read from the run folders alone, whatever ran them.

#include <filesystem>
#include <string>
#include <vector>

#include "validation/check_result.hpp"
#include "validation/report.hpp"
#include "validation/study.hpp"

namespace bendcap::validation {

/// One run of a study as its folder shows it.
struct StudyRow {
  std::string name;
  std::vector<std::string> values;  ///< each parameter's value, as in StudyRun
  /// summary.json's status (complete, failed, interrupted, running), or "not run" (no folder or
  /// no summary.json yet) or "unreadable" (its outputs could not be read: see problem).
  std::string status;
  double t = 0;                     ///< the last time in timeseries.csv
  std::vector<double> finals;       ///< per study column: window_mean over the last window (NaN: none)
  double drift = 0;                 ///< first column: |c(t) - c(t - window)|, whether it is stationary
  double max_volume_change = 0;     ///< from summary.json
  double wall_seconds = 0;          ///< the solver's, over all its attempts (summary.json)
  std::string problem;              ///< why the values are missing
  bool has_values() const { return problem.empty() && status != "not run"; }
};

/// Reads each run's folder runs_dir/NAME (never throws: a problem is kept in its row).
std::vector<StudyRow> collect_study(const Study& study, const std::filesystem::path& runs_dir);

/// study.csv: one row per run; columns run, the parameters, status, t, the study columns,
/// FIRST_drift, max_volume_change, wall_seconds.
void write_study_csv(const std::filesystem::path& file, const Study& study, const std::vector<StudyRow>& rows);
/// study.json: the same with the study's description and the harness's provenance.
void write_study_json(const std::filesystem::path& file, const Study& study, const std::vector<StudyRow>& rows,
                      const ReportInfo& info);
/// For each numeric parameter, the collected columns against it, a curve per combination of the
/// other parameters (the runs with values only).
std::vector<Figure> study_figures(const Study& study, const std::vector<StudyRow>& rows);
/// report.md: the study, the table and the figures.
void write_study_markdown(const std::filesystem::path& file, const Study& study, const std::vector<StudyRow>& rows,
                          const ReportInfo& info, const std::vector<Figure>& figures, const std::string& figure_problem);

}  // namespace bendcap::validation
