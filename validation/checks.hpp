#pragma once
// Evaluating checks from finished runs. Each kind computes named metrics:
//
//   pair      the first run is the reference (axisym), the others are compared with it at the
//             `times` (interpolating timeseries.csv in time):
//               max_rel_diff_a, max_rel_diff_b   max over times of |a - a_ref| / a_ref (b alike)
//               max_abs_diff_D                   max over times of |D - D_ref|
//               convergence_ratio_a, _b          (max_rel_diff of the metric's run) / (that of the
//                                                first compared run): < 1 when refining helps
//             Figures: a, b, D against t; outlines at the times; with several compared runs,
//             the discrepancies against the 3D level.
//   rate      each run's D(t) fitted by D0 exp(-s t) (least squares on ln D over `window`),
//             compared with the `theory` rate (theory.hpp) from the run's own parameters:
//               rel_error_rate                   |s / s_theory - 1|
//   steady    the mean of `column` over `window` against `theory`:  rel_error
//   reference `column` of the run against a digitized curve `reference` (data/reference/ file,
//             columns x, y), at the curve's points with x <= `x_max`:  max_abs_diff
//   golden    `columns` of timeseries.csv against data/golden/`golden` at its rows:  max_abs_drift
//             (with regenerate_golden the file is rewritten and the verdict is "regenerated")
//   family    runs differing in one group (`parameter`: kappa_hat, G, lambda, or a numeric
//             "section.key" such as discretization.level; the paper's figures):
//             `columns` against time overlaid, z = 0 traces at `times`, final values against the
//             parameter (family_check.cpp):
//             (final values: means over the last drift_window, or over the drift_window that
//             ends at `window_end`, if given)
//               final_drift                      |c(t_end) - c(t_end - drift_window)|, first column
//                                                (t_end = window_end, if given)
//               monotone_violation               largest step of the final first column against
//                                                `order` ("decreasing" | "increasing") over the runs
//                                                (at the time `order_at`, if given)
//               max_difference                   max over common times of |c - c_first|, first
//                                                column (per run after the first)
//   profile   `columns` of a snapshot along the z = 0 trace (default loads_z0_t*.csv) against the
//             polar angle at the end of each run (profile_check.cpp; the paper's figure 5):
//               log_magnitude_ratio              |log10(max|c_a| / max|c_b|)| for `ratio` = [c_a, c_b]
//               min_near_tip                     least first column within tip_window of the tips
//   identity  nothing but the metrics every kind has:
//               max_volume_change                |V(t)/V(0) - 1| max over the run (summary.json)
//               final_D                          D at the end of the run

#include <map>
#include <string>

#include "validation/check_result.hpp"
#include "validation/run_data.hpp"

namespace bendcap::validation {

struct EvalContext {
  const std::map<std::string, RunOutcome>* outcomes = nullptr;   ///< by RunSpec::key()
  bool regenerate_golden = false;
  std::string harness_command;                                   ///< for golden file headers
};

/// Evaluates one check. Never throws: a run that failed or output that cannot be read makes
/// every metric of the check an "error" (a failure) and sets `error`.
CheckResult evaluate_check(const Check& check, const EvalContext& ctx);

/// Kind implementations: fill result.metrics (value, run; verdicts are set by evaluate_check),
/// tables, figures. `runs` is parallel to check.runs. They may throw std::runtime_error.
using LoadedRuns = std::vector<RunData>;
void evaluate_pair(const Check& check, const LoadedRuns& runs, CheckResult& result);
void evaluate_rate(const Check& check, const LoadedRuns& runs, CheckResult& result);
void evaluate_steady(const Check& check, const LoadedRuns& runs, CheckResult& result);
void evaluate_reference(const Check& check, const LoadedRuns& runs, CheckResult& result);
void evaluate_golden(const Check& check, const LoadedRuns& runs, const EvalContext& ctx, CheckResult& result);
void evaluate_family(const Check& check, const LoadedRuns& runs, CheckResult& result);
void evaluate_profile(const Check& check, const LoadedRuns& runs, CheckResult& result);

/// Sets the value of every metric spec named `name` about run `label` (or the default run).
void set_metric(const Check& check, CheckResult& result, const std::string& name, const std::string& label, double value);

/// The panel of a, b, D against t for the given runs (pair and golden checks).
Panel history_panel(const std::string& quantity, const LoadedRuns& runs, const std::vector<std::string>& labels,
                    const std::string& time_unit);

}  // namespace bendcap::validation
