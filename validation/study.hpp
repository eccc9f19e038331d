#pragma once
// Parameter studies as data: a study file (data/studies/NAME.toml) names one base case and the
// parameters swept over it; bendcap-validate --study FILE expands it into solver runs, runs them
// resumably (--resume: a complete run is skipped, an unfinished one continued) and collects one
// table (study_table.hpp). A study asserts nothing: it is not a check.
//
//   title = "Figures 3-4: stationary deformation against G and kappa_hat"
//   solver = "3d"                                  # "3d" or "axisym"
//   case = "../cases/paper/fig3_sphere_G0.05.toml" # relative to the study file
//   set = ["time.t_end=20.0"]                      # overrides for every run
//   combine = "grid"                               # grid: every combination (the first parameter
//                                                  # slowest); zip: the i-th values together
//   columns = ["D_xy", "theta_xy", "tt_frequency_orbit"]  # timeseries.csv columns to collect
//   window = 1.0                                   # collected values: means over the last window
//   [[parameter]]
//   name = "G"                                     # G | kappa_hat | lambda | any "section.key"
//   values = [0.0125, 0.025, 0.05, 0.1, 0.2]
//   [[parameter]]
//   name = "kappa_hat"
//   values = [0.0, 0.01, 0.025, 0.0375]
//
// The paper's groups (section 6) set the dimensional inputs of the base case with the other
// parameters applied: lambda sets fluid.viscosity_ratio; G = mu k a_eq / E_s sets
// membrane.elastic_modulus; then kappa_hat = kappa_B / (a_eq^2 E_s) sets bending.modulus.

#include <filesystem>
#include <string>
#include <vector>

#include "validation/suite.hpp"

namespace bendcap::validation {

/// One swept parameter: its name and values as the study file writes them (TOML text).
struct StudyParameter {
  std::string name;                ///< "G", "kappa_hat", "lambda" or "section.key"
  std::vector<std::string> values; ///< TOML text of each value ("0.05", "\"spectral\"")
};

/// One run of a study.
struct StudyRun {
  std::string name;                ///< its folder under OUT/runs: "G0.05-kappa_hat0.01"
  std::vector<std::string> values; ///< the value of each parameter, as shown in the table
  RunSpec spec;                    ///< the solver run, the groups turned into configuration keys
};

struct Study {
  std::filesystem::path file;
  std::string name;                ///< the file's stem
  std::string title;
  std::vector<StudyParameter> parameters;
  std::vector<std::string> columns;
  double window = 1.0;
  std::vector<StudyRun> runs;
};

/// The most runs a study may have (more is a mistake in the file, not a study).
inline constexpr size_t kMaxStudyRuns = 10000;

/// Loads and expands a study file; `set_all` is appended to every run's overrides. Throws
/// UsageError naming the file and what is wrong (a missing case, an unknown parameter or key, a
/// value the base case refuses, a group that cannot be set: G with no flow rate, kappa_hat with
/// E_s = 0, zip lists of unequal lengths, a value that cannot name a folder, more than kMaxStudyRuns).
Study load_study(const std::filesystem::path& file, const std::vector<std::string>& set_all);

}  // namespace bendcap::validation
