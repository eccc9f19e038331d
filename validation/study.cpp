#include "validation/study.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "common/config.hpp"
#include "validation/solver_configs.hpp"
#include "common/json.hpp"
#include "common/output.hpp"

namespace bendcap::validation {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& what) { throw UsageError(file.string() + ": " + what); }

std::string fmt_count(double n) {
  std::ostringstream os;
  os << n;
  return os.str();
}

bool is_group(const std::string& name) { return name == "G" || name == "kappa_hat" || name == "lambda"; }

/// The parameter's part of a run's folder name: the group, or the key without its section.
std::string symbol_of(const std::string& name) { return is_group(name) ? name : name.substr(name.find('.') + 1); }

/// A value as the table shows it: a string without its quotes, a number as written.
std::string shown(const std::string& toml_value) {
  if (toml_value.size() >= 2 && toml_value.front() == '"') return toml_value.substr(1, toml_value.size() - 2);
  return toml_value;
}

/// A value as TOML text: a float in its shortest exact form ("0.0125", not 0.012500000000000001), a
/// string in double quotes.
std::string value_text(const toml::node& v) {
  if (const auto f = v.value_exact<double>()) {
    std::string text = csv_number(*f);
    if (text.find_first_of(".en") == std::string::npos) text += ".0";  // still a float (not inf, nan)
    return text;
  }
  if (const auto text = v.value_exact<std::string>()) return json_string(*text);  // a TOML basic string too
  std::ostringstream os;
  os << toml::toml_formatter(v);
  return os.str();
}

std::vector<StudyParameter> read_parameters(const toml::table& doc, const fs::path& file) {
  const toml::array* list = doc["parameter"].as_array();
  if (!list || list->empty()) fail(file, "no [[parameter]] tables (each: name = \"G\", values = [...])");
  std::vector<StudyParameter> parameters;
  for (const toml::node& node : *list) {
    const toml::table* t = node.as_table();
    if (!t) fail(file, "[[parameter]] must be a table");
    StudyParameter p;
    p.name = (*t)["name"].value_or(std::string());
    if (!is_group(p.name) && p.name.find('.') == std::string::npos)
      fail(file, "parameter \"" + p.name + "\": give G, kappa_hat, lambda or a configuration key section.key");
    if (std::any_of(parameters.begin(), parameters.end(), [&](const StudyParameter& o) { return o.name == p.name; }))
      fail(file, "parameter \"" + p.name + "\" is swept twice");
    const toml::array* values = (*t)["values"].as_array();
    if (!values || values->empty()) fail(file, "parameter \"" + p.name + "\": values must be a non-empty array");
    for (const toml::node& v : *values) {
      if (is_group(p.name) && !v.is_number()) fail(file, "parameter \"" + p.name + "\": its values must be numbers");
      if (!v.is_number() && !v.is_string() && !v.is_boolean())
        fail(file, "parameter \"" + p.name + "\": values must be numbers, strings or booleans");
      p.values.push_back(value_text(v));
    }
    parameters.push_back(std::move(p));
  }
  return parameters;
}

/// Each run's choice of value index per parameter: every combination (the first parameter
/// slowest), or the i-th values of all parameters together.
std::vector<std::vector<size_t>> combinations(const std::vector<StudyParameter>& parameters, const std::string& combine,
                                              const fs::path& file) {
  std::vector<std::vector<size_t>> out;
  double count = combine == "zip" ? double(parameters.front().values.size()) : 1.0;  // before anything is built:
  if (combine != "zip")                                                           // a grid can be astronomical
    for (const StudyParameter& p : parameters) count *= double(p.values.size());
  if (count > double(kMaxStudyRuns))
    fail(file, fmt_count(count) + " runs, more than " + std::to_string(kMaxStudyRuns) +
                   " (split the study" + (combine == "zip" ? std::string(")") : ", or zip lists instead of a grid)"));
  if (combine == "zip") {
    const size_t n = parameters.front().values.size();
    for (const StudyParameter& p : parameters)
      if (p.values.size() != n) fail(file, "combine = \"zip\" needs parameters with equal numbers of values");
    for (size_t i = 0; i < n; ++i) out.emplace_back(parameters.size(), i);
    return out;
  }
  if (combine != "grid") fail(file, "combine must be \"grid\" or \"zip\" (got \"" + combine + "\")");
  std::vector<size_t> index(parameters.size(), 0);
  while (true) {
    out.push_back(index);
    size_t k = parameters.size();
    while (k > 0 && ++index[k - 1] == parameters[k - 1].values.size()) index[--k] = 0;
    if (k == 0) return out;
  }
}

/// The configuration keys of one run: the base overrides, the swept keys and lambda as written,
/// then G and kappa_hat turned into E_s and kappa_B from the resolved configuration so far.
std::vector<std::string> run_sets(const Study& study, const std::vector<std::string>& base, const fs::path& case_file,
                                  SolverKind solver, const std::vector<size_t>& choice, const std::string& run) {
  std::vector<std::string> sets = base;
  std::optional<double> G, kappa_hat;
  for (size_t i = 0; i < study.parameters.size(); ++i) {
    const StudyParameter& p = study.parameters[i];
    const std::string& value = p.values[choice[i]];
    if (p.name == "G") G = std::stod(value);
    else if (p.name == "kappa_hat") kappa_hat = std::stod(value);
    else sets.push_back((p.name == "lambda" ? std::string("fluid.viscosity_ratio") : p.name) + "=" + value);
  }
  const auto resolved = [&] {
    try {
      return load_case(solver, case_file, sets).params;
    } catch (const ConfigError& e) {
      fail(study.file, "run " + run + ": " + e.what());
    }
  };
  RunParams params = resolved();
  if (G) {
    if (!(*G > 0) || !std::isfinite(*G)) fail(study.file, "run " + run + ": G must be a finite number > 0");
    if (params.flow.kind == FlowKind::quiescent || !(params.flow.rate > 0))
      fail(study.file, "run " + run + ": G = mu k a_eq / E_s needs a flow with rate k > 0 in the base case");
    sets.push_back("membrane.elastic_modulus=" +
                   csv_number(params.fluid.viscosity * params.flow.rate * params.shape.equivalent_radius / *G));
    params = resolved();
  }
  if (kappa_hat) {
    if (!(params.membrane.elastic_modulus > 0))
      fail(study.file, "run " + run + ": kappa_hat = kappa_B / (a_eq^2 E_s) needs membrane.elastic_modulus > 0");
    const double a = params.shape.equivalent_radius;
    sets.push_back("bending.modulus=" + csv_number(*kappa_hat * a * a * params.membrane.elastic_modulus));
    resolved();  // the last value is checked too
  }
  return sets;
}

}  // namespace

Study load_study(const fs::path& file, const std::vector<std::string>& set_all) {
  if (!fs::is_regular_file(file)) throw UsageError("no study file " + file.string());
  const toml::table doc = parse_toml_file(file);
  static const std::set<std::string> keys = {"title", "solver", "case", "set", "combine", "columns", "window", "parameter"};
  for (const auto& [key, value] : doc)
    if (!keys.count(std::string(key.str()))) fail(file, "unknown key \"" + std::string(key.str()) + "\"");

  Study study;
  study.file = file;
  study.name = file.stem().string();
  study.title = doc["title"].value_or(study.name);
  const std::string solver = doc["solver"].value_or(std::string());
  if (solver != "axisym" && solver != "3d") fail(file, "solver must be \"axisym\" or \"3d\" (got \"" + solver + "\")");
  const std::string case_name = doc["case"].value_or(std::string());
  if (case_name.empty()) fail(file, "no case (the base case file, relative to the study file)");
  const fs::path case_file = fs::absolute(file).parent_path() / case_name;
  if (!fs::is_regular_file(case_file)) fail(file, "case file " + case_file.string() + " does not exist");
  std::vector<std::string> base;
  if (const toml::array* sets = doc["set"].as_array())
    for (const toml::node& s : *sets) {
      if (!s.is_string()) fail(file, "set must be an array of \"section.key=value\" strings");
      base.push_back(*s.value<std::string>());
    }
  base.insert(base.end(), set_all.begin(), set_all.end());
  if (const toml::array* columns = doc["columns"].as_array())
    for (const toml::node& c : *columns) study.columns.push_back(c.value_or(std::string()));
  if (study.columns.empty()) study.columns = {"D_xy", "theta_xy", "tt_frequency_orbit"};
  study.window = doc["window"].value_or(1.0);
  if (!(study.window > 0) || !std::isfinite(study.window)) fail(file, "window must be a finite number > 0");
  study.parameters = read_parameters(doc, file);

  const SolverKind kind = solver == "axisym" ? SolverKind::axisym : SolverKind::threed;
  const std::vector<std::vector<size_t>> choices =
      combinations(study.parameters, doc["combine"].value_or(std::string("grid")), file);
  std::set<std::string> names;
  for (const std::vector<size_t>& choice : choices) {
    StudyRun run;
    for (size_t i = 0; i < study.parameters.size(); ++i) {
      run.values.push_back(shown(study.parameters[i].values[choice[i]]));
      run.name += (i ? "-" : "") + symbol_of(study.parameters[i].name) + run.values.back();
    }
    if (!is_plain_name(run.name))
      fail(file, "run \"" + run.name + "\" cannot name a folder (" + kPlainName + "): choose plainer values");
    if (!names.insert(run.name).second) fail(file, "two runs would be named " + run.name + " (a value listed twice?)");
    run.spec = {run.name, solver, case_file, run_sets(study, base, case_file, kind, choice, run.name)};
    study.runs.push_back(std::move(run));
  }
  return study;
}

}  // namespace bendcap::validation
