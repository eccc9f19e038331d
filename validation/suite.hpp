#pragma once
// Validation suites as data: a suite file (data/suites/NAME.toml) lists checks; each check names
// its kind, the solver runs it needs (a case file from data/cases/ with --set overrides) and the
// metrics it asserts, each with a tolerance and the reason for that tolerance.
//
//   include = ["quick"]           # optional: the checks of other suites come first (names in
//                                 # data/suites/, or .toml paths relative to this file); no cycles
//   [vars]                        # ${name} in --set strings, titles, descriptions is replaced
//   level3d = 2
//   [[check]]
//   name = "fig2-spheroid"        # unique over all suites; --suite NAME selects it alone
//                                 # names and run labels are plain: letters, digits, - _ ., not starting with .
//   kind = "pair"                 # pair | rate | reference | steady | golden | identity
//   title = "..."
//   runs = [ { label = "axisym", solver = "axisym", case = "axisym/fig2_spheroid.toml", set = [...] }, ... ]
//   [[check.metric]]
//   name = "max_rel_diff_a"       # what the kind computes (see checks.hpp)
//   run = "3d-L2"                 # which run it is about (default: the last one)
//   tolerance = 0.02              # pass when value <= tolerance
//   reason = "..."                # why this tolerance (shown in the report)
// Kind-specific keys (times, theory, window, reference, golden, columns) stay in `options`.

#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace bendcap::validation {

/// Bad usage: an unknown suite or check, a missing case file, a malformed suite file. Exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One solver run: the binary (axisym | 3d), the case file and overrides, as the CLI takes them.
struct RunSpec {
  std::string label;                    ///< short plain name, unique within the check ("axisym", "3d-L2")
  std::string solver;                   ///< "axisym" or "3d"
  std::filesystem::path case_file;      ///< absolute path of the TOML case
  std::vector<std::string> sets;        ///< "section.key=value" overrides, ${vars} substituted
  std::string key() const;              ///< identity of the run: identical runs are shared between checks
};

/// One asserted metric.
struct MetricSpec {
  std::string name;       ///< metric computed by the check kind
  std::string run;        ///< label of the run it concerns ("" = the last run of the check)
  double tolerance = 0;   ///< pass when the value is <= tolerance
  std::string reason;     ///< why this tolerance
};

/// One check of a suite.
struct Check {
  std::string name;
  std::string suite;                    ///< the suite file it came from
  std::string kind;
  std::string title;
  std::string description;
  std::vector<RunSpec> runs;
  std::vector<MetricSpec> metrics;
  toml::table options;                  ///< the whole [[check]] table, for kind-specific keys
  std::set<std::string> var_names;      ///< the names its suite file defines under [vars]
  std::filesystem::path data_dir;       ///< data/ (reference and golden files are relative to it)

  double number(const std::string& key, double fallback) const;
  std::vector<double> numbers(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback = "") const;
  std::vector<std::string> texts(const std::string& key) const;  ///< an array of strings
};

/// Where the harness finds its inputs.
struct SuiteContext {
  std::filesystem::path data_dir;                   ///< data/ (cases/, suites/, reference/, golden/)
  std::map<std::string, std::string> var_overrides; ///< --var NAME=VALUE, replacing [vars] values
  std::vector<std::string> set_all;                 ///< --set-all k=v: appended to every run's overrides
  bool regenerate_golden = false;                   ///< --regenerate-golden: golden files may be missing
};

/// A TOML file of the harness (suite, study); UsageError "FILE:LINE: what" when it does not parse.
toml::table parse_toml_file(const std::filesystem::path& file);

/// Whether s can name a folder or file under the harness's --out (check names, run labels, study
/// runs): letters, digits, '-', '_' and '.', not starting with '.', so that none can leave it.
bool is_plain_name(const std::string& s);
inline constexpr const char* kPlainName = "letters, digits, '-', '_' and '.', not starting with '.'";

/// The suite names available in data/suites/ (file stems), sorted.
std::vector<std::string> list_suites(const SuiteContext& ctx);

/// Loads a suite file (a name in data/suites/ or a path ending in .toml) and returns its checks.
/// The whole suite is checked before anything runs: throws UsageError naming the file and what is
/// wrong (a missing case file included, a case path that resolves outside data/cases/, a check
/// name or run label that is not a plain name, an include cycle, shown file by file, a check name
/// defined twice, two runs labelled alike in a check or writing one run folder, a negative or
/// non-finite tolerance, a missing reference or golden file).
std::vector<Check> load_suite(const SuiteContext& ctx, const std::string& name_or_path);

/// Resolves each selector (a suite name, a suite file path, or the name of one check in any suite)
/// to checks, in order, without duplicates. Throws UsageError for an unknown selector, for two
/// runs of the selection that would write one run folder, and for a --var that no selected
/// suite defines under [vars].
std::vector<Check> select_checks(const SuiteContext& ctx, const std::vector<std::string>& selectors);

}  // namespace bendcap::validation
