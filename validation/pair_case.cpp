#include "validation/pair_case.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

#include <toml++/toml.h>

#include "common/config.hpp"
#include "common/output.hpp"
#include "validation/solver_configs.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;

namespace {

// The case file's stem as a plain name (letters, digits, - _ .): the check's name and its folders.
std::string plain_name(const fs::path& file) {
  std::string name = file.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  if (name.empty() || name.front() == '.') name = "case" + name;
  return name;
}

RunParams read_case(const PairRequest& r, SolverKind solver) {
  try {
    return load_case(solver, r.case_file, r.sets).params;
  } catch (const ConfigError& e) {
    const std::string who = solver == SolverKind::axisym ? "the axisymmetric solver" : "the 3D solver";
    throw UsageError("--pair: " + who + " cannot run this case: " + e.what());
  }
}

/// UsageError if the case sets a [discretization]: each solver has its own.
void require_physics_only(const fs::path& case_file) {
  std::string text;
  try {
    text = config_detail::read_config_file(case_file);
  } catch (const ConfigError& e) {
    throw UsageError(std::string("--pair: ") + e.what());
  }
  toml::table parsed;
  try {
    parsed = toml::parse(text, case_file.string());
  } catch (const toml::parse_error&) {
    return;  // reading it as a configuration says what is wrong
  }
  if (parsed.contains("discretization")) {
    throw UsageError("--pair: " + case_file.string() +
                     " has a [discretization] section: a --pair case gives the physics, and each solver has its own "
                     "discretization; leave it out and choose the resolutions with --elements N (axisym) and "
                     "--level3d N (3D)");
  }
}

}  // namespace

Check pair_check_for_case(const PairRequest& request, const fs::path& data_dir) {
  require_physics_only(request.case_file);
  PairRequest axisym_request = request, threed = request;  // each run's request: the same with its resolution
  axisym_request.sets.push_back("discretization.elements=" + std::to_string(request.elements));
  threed.sets.push_back("discretization.level=" + std::to_string(request.level3d));
  const RunParams axisym = read_case(axisym_request, SolverKind::axisym);
  (void)read_case(threed, SolverKind::threed);

  const double t_end = axisym.time.t_end;
  std::vector<double> times = request.times;
  if (times.empty()) times = {t_end / 3.0, 2.0 * t_end / 3.0, t_end};
  std::sort(times.begin(), times.end());
  for (double t : times)
    if (!(t >= 0.0 && t <= t_end))
      throw UsageError("--times: " + csv_number(t) + " is outside [0, time.t_end = " + csv_number(t_end) + "]");
  std::string snapshots;
  for (double t : times) snapshots += (snapshots.empty() ? "" : ", ") + csv_number(t);

  Check c;
  c.name = "pair-" + plain_name(request.case_file);
  c.suite = "--pair";
  c.kind = "pair";
  c.title = "Axisymmetric (" + std::to_string(request.elements) + " elements) and 3D (level " +
            std::to_string(request.level3d) + ") solvers on " +
            request.case_file.filename().string();
  c.description = "bendcap-validate --pair " + request.case_file.string() +
                  ": the 3D run against the axisymmetric reference at t = " + snapshots + ".";
  c.data_dir = data_dir;
  const fs::path case_file = fs::absolute(request.case_file);
  const std::string snapshot_set = "output.snapshots=[" + snapshots + "]";
  std::vector<std::string> axisym_sets = axisym_request.sets, threed_sets = threed.sets;
  axisym_sets.push_back(snapshot_set);
  threed_sets.push_back(snapshot_set);
  c.runs.push_back({"axisym", "axisym", case_file, axisym_sets});
  c.runs.push_back({"3d-L" + std::to_string(request.level3d), "3d", case_file, threed_sets});
  const double no_tolerance = std::numeric_limits<double>::infinity();
  for (const char* metric : {"max_rel_diff_a", "max_rel_diff_b", "max_abs_diff_D"})
    c.metrics.push_back({metric, c.runs.back().label, no_tolerance, "a comparison of the user's case: no tolerance"});
  toml::array time_array;
  for (double t : times) time_array.push_back(t);
  c.options.insert("times", time_array);
  c.options.insert("time_unit", "the case's time unit");
  return c;
}

}  // namespace bendcap::validation
