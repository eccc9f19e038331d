#pragma once
// The harness's outputs in OUT/: results.json (every metric with value, tolerance and verdict,
// runs with commands and wall times, versions), figures/figures.json (the figure data, drawn by
// validation/scripts/plot_figures.py into figures/*.png), report.md and report.html (the PNGs
// embedded as base64, so the file is self-contained), and validation.md (the docs page).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "common/provenance.hpp"
#include "validation/check_result.hpp"

namespace bendcap::validation {

/// The harness run as a whole.
struct ReportInfo {
  Provenance provenance;                ///< of bendcap-validate (each run's is in its summary.json)
  std::string command;                  ///< the bendcap-validate command line
  std::vector<std::string> selectors;   ///< the --suite arguments
  std::string started_utc;
  double wall_seconds = 0;
  int jobs = 1;
};

/// results.json.
void write_results_json(const std::filesystem::path& file, const ReportInfo& info, const std::vector<CheckResult>& results);

/// figures/figures.json: [{file, caption, panels: [{title, xlabel, ylabel, log_y, equal_aspect, integer_x,
/// series: [{label, x, y, style, color}]}]}].
void write_figure_data(const std::filesystem::path& file, const std::vector<CheckResult>& results);
void write_figure_data(const std::filesystem::path& file, const std::vector<Figure>& figures);

/// Runs `python script figures.json` (validation/run_pool.hpp run_logged: no shell) to draw the
/// PNGs next to it. Returns "" on success, else the reason (the report is then written without
/// figures and says so, and the harness exits 1).
std::string render_figures(const std::string& python, const std::filesystem::path& script,
                           const std::filesystem::path& figure_data);

/// report.md (figures linked as files) and report.html (figures embedded).
void write_markdown(const std::filesystem::path& file, const ReportInfo& info, const std::vector<CheckResult>& results,
                    const std::string& figure_problem);
/// validation.md: the summary and the checks' tables without what depends on the machine (wall
/// times, paths, figures), for docs/validation.md (scripts/validation_docs.sh copies it there).
void write_docs_page(const std::filesystem::path& file, const ReportInfo& info, const std::vector<CheckResult>& results);
void write_html(const std::filesystem::path& file, const ReportInfo& info, const std::vector<CheckResult>& results,
                const std::filesystem::path& figure_dir, const std::string& figure_problem);

/// A markdown table cell: '|' escaped, line breaks as spaces.
std::string md_cell(std::string s);
/// A markdown table.
void md_table(std::ostream& os, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
/// "commit 1a2b3c4d5e6f (modified), GNU 12.2.0 Release -O3 ..., Intel(R) ... (2 CPUs)".
std::string build_line(const Provenance& p);

/// Base64 of a file's bytes ("" if it cannot be read).
std::string base64_file(const std::filesystem::path& file);

}  // namespace bendcap::validation
