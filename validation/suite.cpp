#include "validation/suite.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace bendcap::validation {
namespace fs = std::filesystem;

std::string RunSpec::key() const {
  std::string k = solver + "|" + case_file.string();
  for (const std::string& s : sets) k += "|" + s;
  return k;
}

double Check::number(const std::string& key, double fallback) const {
  if (const auto v = options[key].value<double>()) return *v;
  return fallback;
}

std::vector<double> Check::numbers(const std::string& key) const {
  std::vector<double> out;
  if (const toml::array* a = options[key].as_array())
    for (const toml::node& n : *a)
      if (const auto v = n.value<double>()) out.push_back(*v);
  return out;
}

std::string Check::text(const std::string& key, const std::string& fallback) const {
  return options[key].value_or(fallback);
}

std::vector<std::string> Check::texts(const std::string& key) const {
  std::vector<std::string> out;
  if (const toml::array* a = options[key].as_array())
    for (const toml::node& n : *a)
      if (const auto v = n.value<std::string>()) out.push_back(*v);
  return out;
}

toml::table parse_toml_file(const fs::path& file) {
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << file.string() << ":" << e.source().begin.line << ": " << e.description();
    throw UsageError(os.str());
  }
}

bool is_plain_name(const std::string& s) {
  const auto plain = [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_' ||
           ch == '.';
  };
  return !s.empty() && s.front() != '.' && std::all_of(s.begin(), s.end(), plain);
}

namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw UsageError(file.string() + ": " + what);
}

// True when p, resolved canonically (symbolic links, "..", an absolute path), lies inside root.
bool resolves_inside(const fs::path& p, const fs::path& root) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(root, ec);
  if (ec) return false;
  const fs::path c = fs::weakly_canonical(p, ec);
  if (ec) return false;
  const auto [ri, ci] = std::mismatch(r.begin(), r.end(), c.begin(), c.end());
  return ri == r.end() && ci != c.end();
}

// Replaces ${name} by vars[name]; an unknown name is an error.
std::string substitute(const std::string& s, const std::map<std::string, std::string>& vars, const fs::path& file) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "${") == 0) {
      const size_t end = s.find('}', i);
      if (end == std::string::npos) fail(file, "unterminated ${ in \"" + s + "\"");
      const std::string name = s.substr(i + 2, end - i - 2);
      const auto it = vars.find(name);
      if (it == vars.end()) fail(file, "unknown variable ${" + name + "} in \"" + s + "\" (define it under [vars])");
      out += it->second;
      i = end + 1;
    } else {
      out += s[i++];
    }
  }
  return out;
}

std::string node_text(const toml::node& n) {
  if (const auto s = n.value_exact<std::string>()) return *s;
  std::ostringstream os;
  os << toml::toml_formatter(n);  // integers and floats as TOML writes them
  return os.str();
}

RunSpec read_run(const toml::table& t, const SuiteContext& ctx, const std::map<std::string, std::string>& vars,
                 const fs::path& file, const std::string& check) {
  RunSpec r;
  r.label = t["label"].value_or(std::string());
  r.solver = t["solver"].value_or(std::string());
  const std::string case_name = t["case"].value_or(std::string());
  if (r.label.empty() || case_name.empty()) fail(file, "check " + check + ": every run needs label and case");
  if (!is_plain_name(r.label))
    fail(file, "check " + check + ": run label \"" + r.label + "\" is not a plain name (" + kPlainName +
                   "): it names the run's folder OUT/runs/" + check + "-LABEL");
  if (r.solver != "axisym" && r.solver != "3d")
    fail(file, "check " + check + ", run " + r.label + ": solver must be \"axisym\" or \"3d\" (got \"" + r.solver + "\")");
  r.case_file = ctx.data_dir / "cases" / case_name;
  if (!resolves_inside(r.case_file, ctx.data_dir / "cases"))
    fail(file, "check " + check + ", run " + r.label + ": case = \"" + case_name + "\" leaves " +
                   (ctx.data_dir / "cases").string() + " (give a path relative to it)");
  if (!fs::is_regular_file(r.case_file))
    fail(file, "check " + check + ", run " + r.label + ": case file " + r.case_file.string() + " does not exist");
  if (const toml::array* sets = t["set"].as_array())
    for (const toml::node& s : *sets) r.sets.push_back(substitute(s.value_or(std::string()), vars, file));
  r.sets.insert(r.sets.end(), ctx.set_all.begin(), ctx.set_all.end());
  return r;
}

// The data files a check names exist, inside their folders of data/ (--regenerate-golden writes
// the golden file, which need not exist then).
void check_data_files(const Check& c, const SuiteContext& ctx, const fs::path& file) {
  const auto check_file = [&](const std::string& key, const std::string& name, bool must_exist) {
    const fs::path dir = ctx.data_dir / key;  // data/reference/, data/golden/
    const std::string where = "check " + c.name + ": " + key + " = \"" + name + "\"";
    if (!resolves_inside(dir / name, dir)) fail(file, where + " leaves " + dir.string() + " (give a file name in it)");
    if (must_exist && !fs::is_regular_file(dir / name))
      fail(file, where + ": no file " + (dir / name).string() + (key == "golden" ? " (make it with --regenerate-golden)" : ""));
  };
  if (c.kind == "reference") {
    if (c.text("reference").empty()) fail(file, "check " + c.name + ": give the published curve, reference = \"FILE.csv\"");
    check_file("reference", c.text("reference"), true);
  }
  if (c.kind == "golden") check_file("golden", c.text("golden", c.name + ".csv"), !ctx.regenerate_golden);
}

// Every check name once, and each run folder OUT/runs/CHECK-LABEL written by one run only: the
// first check that needs a run names its folder (distinct_runs); two different runs there would
// overwrite each other's outputs, and each check would read the other's.
void check_unique(const std::vector<Check>& checks, const std::string& where) {
  std::map<std::string, std::string> suite_of;  // check name -> its suite file
  std::set<std::string> keys, folders;
  for (const Check& c : checks) {
    if (const auto [it, fresh] = suite_of.emplace(c.name, c.suite); !fresh)
      throw UsageError(where + ": check " + c.name + " is defined twice (suites " + it->second + " and " + c.suite + ")");
    for (const RunSpec& r : c.runs)
      if (keys.insert(r.key()).second && !folders.insert(c.name + "-" + r.label).second)
        throw UsageError(where + ": check " + c.name + ", run " + r.label + ": another run writes the same folder OUT/runs/" +
                         c.name + "-" + r.label + " (rename the check or the label)");
  }
}

// A suite by name (data/suites/NAME.toml) or a path ending in .toml, relative to `base`.
fs::path suite_file(const SuiteContext& ctx, const std::string& name_or_path, const fs::path& base) {
  if (name_or_path.ends_with(".toml")) return base / name_or_path;
  return ctx.data_dir / "suites" / (name_or_path + ".toml");
}

const std::set<std::string> kKinds = {"pair", "rate", "reference", "steady", "golden", "family", "profile", "identity"};

}  // namespace

std::vector<std::string> list_suites(const SuiteContext& ctx) {
  std::vector<std::string> names;
  const fs::path dir = ctx.data_dir / "suites";
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// Loads one suite file and, first, the suites it includes. `chain` holds the files being loaded,
// the outermost first: a file already in it closes an include cycle. A file loaded before through
// another include (a diamond; `loaded` holds canonical paths) adds nothing again.
std::vector<Check> load_suite_file(const SuiteContext& ctx, const fs::path& file, std::vector<fs::path>& chain,
                                   std::set<fs::path>& loaded) {
  if (!fs::is_regular_file(file)) throw UsageError("no suite file " + file.string());
  const auto same_file = [&](const fs::path& p) { return fs::equivalent(p, file); };
  if (const auto first = std::find_if(chain.begin(), chain.end(), same_file); first != chain.end()) {
    std::string cycle;
    for (auto it = first; it != chain.end(); ++it) cycle += it->string() + " -> ";
    fail(chain.back(), "include cycle: " + cycle + file.string());
  }
  if (!loaded.insert(fs::weakly_canonical(file)).second) return {};
  const toml::table doc = parse_toml_file(file);
  std::map<std::string, std::string> vars;
  if (const toml::table* v = doc["vars"].as_table())
    for (const auto& [k, n] : *v) vars[std::string(k.str())] = node_text(n);
  for (const auto& [k, v] : ctx.var_overrides)
    if (vars.count(k)) vars[k] = v;

  std::vector<Check> checks;
  chain.push_back(file);
  const toml::array* inc = doc["include"].as_array();
  if (inc)  // include = ["quick"]: those checks first
    for (const toml::node& n : *inc) {
      const std::string name = n.value_or(std::string());
      if (name.empty()) fail(file, "include lists a suite name that is empty or not a string");
      for (Check& c : load_suite_file(ctx, suite_file(ctx, name, file.parent_path()), chain, loaded))
        checks.push_back(std::move(c));
    }
  chain.pop_back();
  const toml::array* list = doc["check"].as_array();
  if ((!list || list->empty()) && (!inc || inc->empty())) fail(file, "no [[check]] tables (and no include)");
  if (!list) return checks;  // a suite made of included suites only
  for (const toml::node& node : *list) {
    const toml::table* t = node.as_table();
    if (!t) fail(file, "[[check]] must be a table");
    Check c;
    c.suite = file.stem().string();
    c.options = *t;
    c.data_dir = ctx.data_dir;
    for (const auto& [k, v] : vars) c.var_names.insert(k);
    c.name = (*t)["name"].value_or(std::string());
    c.kind = (*t)["kind"].value_or(std::string());
    c.title = substitute((*t)["title"].value_or(c.name), vars, file);
    c.description = substitute((*t)["description"].value_or(std::string()), vars, file);
    if (c.name.empty()) fail(file, "a [[check]] has no name");
    if (!is_plain_name(c.name))
      fail(file, "check name \"" + c.name + "\" is not a plain name (" + kPlainName + "): it names folders and files under OUT");
    if (!kKinds.count(c.kind)) fail(file, "check " + c.name + ": unknown kind \"" + c.kind + "\"");
    check_data_files(c, ctx, file);
    if (const toml::array* runs = (*t)["runs"].as_array())
      for (const toml::node& r : *runs) {
        const toml::table* rt = r.as_table();
        if (!rt) fail(file, "check " + c.name + ": every entry of runs must be a table { label, solver, case }");
        c.runs.push_back(read_run(*rt, ctx, vars, file, c.name));
        if (std::count_if(c.runs.begin(), c.runs.end(), [&](const RunSpec& o) { return o.label == c.runs.back().label; }) > 1)
          fail(file, "check " + c.name + ": two runs labelled \"" + c.runs.back().label +
                         "\" (a label names the run's folder and its metrics: one per run)");
      }
    if (c.runs.empty()) fail(file, "check " + c.name + ": no runs");
    if (const toml::array* metrics = (*t)["metric"].as_array())
      for (const toml::node& m : *metrics) {
        const toml::table* mt = m.as_table();
        if (!mt) fail(file, "check " + c.name + ": every [[check.metric]] must be a table");
        MetricSpec s;
        s.name = (*mt)["name"].value_or(std::string());
        s.run = (*mt)["run"].value_or(std::string());
        const auto tol = (*mt)["tolerance"].value<double>();
        s.reason = (*mt)["reason"].value_or(std::string());
        if (s.name.empty() || !tol) fail(file, "check " + c.name + ": every metric needs name and tolerance");
        if (s.reason.empty()) fail(file, "check " + c.name + ", metric " + s.name + ": give the tolerance's reason");
        s.tolerance = *tol;
        if (!std::isfinite(s.tolerance) || s.tolerance < 0) {
          std::ostringstream got;
          got << s.tolerance;
          fail(file, "check " + c.name + ", metric " + s.name + ": tolerance must be a finite number >= 0 (got " + got.str() + ")");
        }
        if (!s.run.empty() && std::none_of(c.runs.begin(), c.runs.end(), [&](const RunSpec& r) { return r.label == s.run; }))
          fail(file, "check " + c.name + ", metric " + s.name + ": no run labelled " + s.run);
        c.metrics.push_back(s);
      }
    if (c.metrics.empty()) fail(file, "check " + c.name + ": no [[check.metric]]");
    checks.push_back(std::move(c));
  }
  return checks;
}

}  // namespace

std::vector<Check> load_suite(const SuiteContext& ctx, const std::string& name_or_path) {
  std::vector<fs::path> chain;
  std::set<fs::path> loaded;
  const fs::path file = suite_file(ctx, name_or_path, {});
  std::vector<Check> checks = load_suite_file(ctx, file, chain, loaded);
  check_unique(checks, file.string());
  return checks;
}

std::vector<Check> select_checks(const SuiteContext& ctx, const std::vector<std::string>& selectors) {
  std::vector<Check> out;
  std::set<std::string> seen;
  const auto add = [&](std::vector<Check> checks) {
    for (Check& c : checks)
      if (seen.insert(c.name).second) out.push_back(std::move(c));
  };
  const std::vector<std::string> suites = list_suites(ctx);
  for (const std::string& sel : selectors) {
    if (sel.ends_with(".toml") || std::count(suites.begin(), suites.end(), sel)) {
      add(load_suite(ctx, sel));
      continue;
    }
    bool found = false;
    for (const std::string& s : suites) {
      std::vector<Check> checks = load_suite(ctx, s);
      checks.erase(std::remove_if(checks.begin(), checks.end(), [&](const Check& c) { return c.name != sel; }), checks.end());
      if (!checks.empty()) {
        add(std::move(checks));
        found = true;
        break;
      }
    }
    if (!found) {
      std::string known;
      for (const std::string& s : suites) known += (known.empty() ? "" : ", ") + s;
      throw UsageError("unknown suite or check \"" + sel + "\" (suites: " + known + "; --list shows the checks)");
    }
  }
  check_unique(out, "the selected checks");
  std::set<std::string> defined;
  for (const Check& c : out) defined.insert(c.var_names.begin(), c.var_names.end());
  for (const auto& [name, value] : ctx.var_overrides) {
    if (defined.count(name)) continue;
    std::string known;
    for (const std::string& d : defined) known += (known.empty() ? "" : ", ") + d;
    throw UsageError("--var " + name + "=" + value + ": no selected suite defines " + name + " under [vars] (" +
                     (known.empty() ? "they define none" : "defined: " + known) + ")");
  }
  return out;
}

}  // namespace bendcap::validation
