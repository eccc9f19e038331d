// The harness's own pieces: suite files (variables, includes, errors), CSV reading and time
// interpolation, metric verdicts, the theory formulas, the decay-rate fit on a synthetic run,
// base64 for the embedded figures, study files.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <tuple>

#include "common/config.hpp"
#include "common/output.hpp"
#include "common/tests/scratch_files.hpp"
#include "threed/config.hpp"
#include "validation/checks.hpp"
#include "validation/report.hpp"
#include "validation/study.hpp"
#include "validation/theory.hpp"

namespace bendcap::validation {
namespace {
namespace fs = std::filesystem;

// A fresh directory, removed when the test ends (common/tests/scratch_files.hpp).
fs::path temp_dir(const std::string& name) { return testing_support::scratch_dir("harness_test_" + name); }

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A finished synthetic run in dir: its timeseries.csv and config.toml, and a summary.json.
void write_run(const fs::path& dir, const std::string& timeseries, const std::string& config) {
  write(dir / "timeseries.csv", timeseries);
  write(dir / "config.toml", config);
  write(dir / "summary.json", "{\"version\": \"test\", \"wall_seconds\": 0.0, \"max_volume_change\": 0.0}\n");
}

RunOutcome finished(const fs::path& dir) { return RunOutcome{dir, "cmd", 0, 0.0, 0.0, "", dir / "solver.log"}; }

// A check of the given kind over synthetic runs under dir; `columns` as its option of that name.
Check synthetic_check(const std::string& kind, const fs::path& dir, std::initializer_list<const char*> columns = {}) {
  Check c;
  c.name = "synthetic";
  c.kind = kind;
  c.data_dir = dir;
  if (columns.size() > 0) {
    toml::array a;
    for (const char* name : columns) a.push_back(name);
    c.options.insert("columns", a);
  }
  return c;
}

// A suite of one check with one run, as TOML text (`extra` goes into the [[check]] table).
std::string one_check_suite(const std::string& check, const std::string& label, const std::string& case_path,
                            const std::string& extra = "", const std::string& kind = "identity") {
  return "[[check]]\nname = '" + check + "'\nkind = \"" + kind + "\"\n" + extra + "runs = [{ label = '" + label +
         "', solver = \"axisym\", case = '" + case_path + "' }]\n"
         "[[check.metric]]\nname = \"final_D\"\ntolerance = 1.0\nreason = \"r\"\n";
}

// The message of the UsageError that loading `suite` throws ("" if it loads).
std::string load_error(const SuiteContext& ctx, const fs::path& suite) {
  try {
    load_suite(ctx, suite.string());
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

SuiteContext repo_context() {
  SuiteContext ctx;
  ctx.data_dir = fs::path(BENDCAP_SOURCE_DIR) / "data";
  return ctx;
}

TEST(HarnessSuite, ShippedSuitesLoadAndNameUniqueChecks) {
  const SuiteContext ctx = repo_context();
  for (const char* s : {"quick", "full", "paper-fig3", "paper-fig3-level4", "paper-fig4", "paper-fig5", "paper-fig6",
                        "paper-fig7", "paper-fig8"}) {
    const std::vector<Check> checks = load_suite(ctx, s);
    EXPECT_FALSE(checks.empty()) << s;
    for (const Check& c : checks)
      for (const MetricSpec& m : c.metrics) EXPECT_FALSE(m.reason.empty()) << c.name << " " << m.name;
  }
  // full includes quick: selecting both gives each check once
  const auto both = select_checks(ctx, {"quick", "full"});
  EXPECT_EQ(both.size(), load_suite(ctx, "full").size());
}

TEST(HarnessSuite, VariablesAreSubstitutedAndOverridable) {
  SuiteContext ctx = repo_context();
  const auto find = [](const std::vector<Check>& cs) {
    for (const Check& c : cs)
      if (c.name == "fig2-spheroid") return c.runs.at(1).sets.at(0);
    return std::string();
  };
  EXPECT_EQ(find(select_checks(ctx, {"fig2-spheroid"})).rfind("discretization.level=", 0), 0u);
  ctx.var_overrides["level3d"] = "3";
  EXPECT_EQ(find(select_checks(ctx, {"fig2-spheroid"})), "discretization.level=3");
}

TEST(HarnessSuite, BadSuitesAreUsageErrorsNamingTheProblem) {
  const SuiteContext ctx = repo_context();
  EXPECT_THROW(select_checks(ctx, {"no-such-suite-or-check"}), UsageError);
  const fs::path d = temp_dir("bad_suite");
  write(d / "unknown_var.toml",
        "[[check]]\nname = \"x\"\nkind = \"identity\"\n"
        "runs = [{ label = \"a\", solver = \"axisym\", case = \"axisym/drop_l2.toml\", set = [\"time.t_end=${nope}\"] }]\n"
        "[[check.metric]]\nname = \"final_D\"\ntolerance = 1.0\nreason = \"r\"\n");
  try {
    load_suite(ctx, (d / "unknown_var.toml").string());
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("${nope}"), std::string::npos) << e.what();
  }
  write(d / "no_reason.toml",
        "[[check]]\nname = \"x\"\nkind = \"identity\"\n"
        "runs = [{ label = \"a\", solver = \"axisym\", case = \"axisym/drop_l2.toml\" }]\n"
        "[[check.metric]]\nname = \"final_D\"\ntolerance = 1.0\n");
  EXPECT_THROW(load_suite(ctx, (d / "no_reason.toml").string()), UsageError);
}

// Labels and check names name folders under --out: only plain names load. Case paths resolve
// canonically inside data/cases/ (a "..", an absolute path or a symbolic link out is refused).
TEST(HarnessSuite, NamesAndCasePathsCannotLeaveTheirFolders) {
  const fs::path d = temp_dir("escapes");
  SuiteContext ctx;
  ctx.data_dir = d / "data";
  write(ctx.data_dir / "cases" / "axisym" / "ok.toml", "");
  write(d / "outside.toml", "");
  fs::create_symlink(d / "outside.toml", ctx.data_dir / "cases" / "link.toml");
  const fs::path suite = d / "suite.toml";
  for (const char* label : {"/../../../../../../victim", "../victim", "a/b", ".hidden", "a b", "x*"}) {
    write(suite, one_check_suite("c", label, "axisym/ok.toml"));
    const std::string e = load_error(ctx, suite);
    EXPECT_NE(e.find(suite.string()), std::string::npos) << e;
    EXPECT_NE(e.find("run label \"" + std::string(label) + "\" is not a plain name"), std::string::npos) << e;
  }
  for (const char* name : {"../c", "c/d", ".c"}) {
    write(suite, one_check_suite(name, "a", "axisym/ok.toml"));
    EXPECT_NE(load_error(ctx, suite).find("is not a plain name"), std::string::npos) << name;
  }
  for (const char* label : {"k0.15-smoothed", "L2", "a_b", "3d"}) {
    write(suite, one_check_suite("c-1.x", label, "axisym/ok.toml"));
    EXPECT_EQ(load_error(ctx, suite), "") << label;
  }
  const std::string outside = (d / "outside.toml").string();
  for (const std::string& case_path : {std::string("../../outside.toml"), outside, std::string("link.toml"),
                                       std::string("axisym/../../../outside.toml")}) {
    write(suite, one_check_suite("c", "a", case_path));
    const std::string e = load_error(ctx, suite);
    EXPECT_NE(e.find("case = \"" + case_path + "\" leaves"), std::string::npos) << e;
  }
  write(suite, one_check_suite("c", "a", "axisym/../axisym/ok.toml"));  // ".." that stays inside
  EXPECT_EQ(load_error(ctx, suite), "");
  // --regenerate-golden writes the golden file: it stays inside data/golden/.
  write(suite, one_check_suite("c", "a", "axisym/ok.toml", "golden = '../../escaped.csv'\n", "golden"));
  const std::string e = load_error(ctx, suite);
  EXPECT_NE(e.find("golden = \"../../escaped.csv\" leaves"), std::string::npos) << e;
}

// Includes that come back to a file being loaded are refused with the cycle, file by file, at
// any length; a suite included twice along different paths (a diamond) is no cycle.
TEST(HarnessSuite, IncludeCyclesAreUsageErrorsShowingTheCycle) {
  const fs::path d = temp_dir("include_cycle");
  const SuiteContext ctx = repo_context();
  const std::string check = one_check_suite("c", "a", "axisym/drop_l2.toml");
  const fs::path a = d / "a.toml", b = d / "b.toml", c = d / "c.toml", self = d / "self.toml";
  write(a, "include = [\"b.toml\"]\n" + check);
  write(b, "include = [\"c.toml\"]\n");
  write(c, "include = [\"a.toml\"]\n");
  write(self, "include = [\"self.toml\"]\n");
  EXPECT_EQ(load_error(ctx, a), c.string() + ": include cycle: " + a.string() + " -> " + b.string() + " -> " + c.string() +
                                    " -> " + a.string());
  EXPECT_EQ(load_error(ctx, b), a.string() + ": include cycle: " + b.string() + " -> " + c.string() + " -> " + a.string() +
                                    " -> " + b.string());
  EXPECT_EQ(load_error(ctx, self), self.string() + ": include cycle: " + self.string() + " -> " + self.string());
  write(a, "include = [\"b.toml\", \"c.toml\"]\n");  // a -> b -> c and a -> c
  write(b, "include = [\"c.toml\"]\n" + check);
  write(c, one_check_suite("d", "a", "axisym/drop_l2.toml"));
  EXPECT_EQ(load_error(ctx, a), "");
  EXPECT_EQ(load_suite(ctx, a.string()).size(), 2u);  // c's check once
  write(b, "include = [\"c.toml\"]\n");  // b adds nothing but c, which a loads again
  write(a, "include = [\"c.toml\", \"b.toml\"]\n");
  EXPECT_EQ(load_suite(ctx, a.string()).size(), 1u);
}

// Everything a run could trip over later is refused at load time, before any solver starts.
TEST(HarnessSuite, DuplicatesAndBadValuesAreUsageErrorsAtLoadTime) {
  const fs::path d = temp_dir("load_time");
  SuiteContext ctx = repo_context();
  const fs::path suite = d / "suite.toml";
  const auto expect_error = [&](const std::string& text, const std::string& what) {
    write(suite, text);
    const std::string e = load_error(ctx, suite);
    EXPECT_EQ(e.rfind(suite.string() + ": ", 0), 0u) << e;
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  const std::string run = "{ label = \"a\", solver = \"axisym\", case = \"axisym/drop_l2.toml\" }";
  const std::string metric = "[[check.metric]]\nname = \"final_D\"\ntolerance = 1.0\nreason = \"r\"\n";
  expect_error("[[check]]\nname = \"c\"\nkind = \"identity\"\nruns = [" + run + ", " + run + "]\n" + metric,
               "check c: two runs labelled \"a\"");
  expect_error(one_check_suite("c", "a", "axisym/drop_l2.toml") + one_check_suite("c", "b", "axisym/bending_l2.toml"),
               "check c is defined twice");
  // check "x" run "y-z" and check "x-y" run "z": both OUT/runs/x-y-z, different runs
  expect_error(one_check_suite("x", "y-z", "axisym/drop_l2.toml") + one_check_suite("x-y", "z", "axisym/bending_l2.toml"),
               "check x-y, run z: another run writes the same folder OUT/runs/x-y-z");
  write(suite, one_check_suite("x", "y-z", "axisym/drop_l2.toml") + one_check_suite("x-y", "z", "axisym/drop_l2.toml"));
  EXPECT_EQ(load_error(ctx, suite), "");  // the same run, shared: one folder
  for (const char* tolerance : {"-1e-3", "nan", "inf", "-inf"})
    expect_error("[[check]]\nname = \"c\"\nkind = \"identity\"\nruns = [" + run + "]\n[[check.metric]]\nname = \"final_D\"\n"
                 "tolerance = " + std::string(tolerance) + "\nreason = \"r\"\n",
                 "check c, metric final_D: tolerance must be a finite number >= 0");
  expect_error(one_check_suite("c", "a", "axisym/drop_l2.toml", "reference = \"no_such.csv\"\n", "reference"),
               "check c: reference = \"no_such.csv\": no file");
  expect_error(one_check_suite("c", "a", "axisym/drop_l2.toml", "", "reference"), "give the published curve");
  const std::string golden = one_check_suite("c", "a", "axisym/drop_l2.toml", "golden = \"no_such.csv\"\n", "golden");
  expect_error(golden, "check c: golden = \"no_such.csv\": no file");
  ctx.regenerate_golden = true;  // it is about to be made
  write(suite, golden);
  EXPECT_EQ(load_error(ctx, suite), "");
}

// --var must name a [vars] value of a selected suite.
TEST(HarnessSuite, AVarNoSelectedSuiteDefinesIsAUsageError) {
  SuiteContext ctx = repo_context();
  ctx.var_overrides["level3d"] = "2";
  EXPECT_FALSE(select_checks(ctx, {"quick"}).empty());
  EXPECT_FALSE(select_checks(ctx, {"fig2-spheroid"}).empty());
  ctx.var_overrides["levle3d"] = "2";
  try {
    select_checks(ctx, {"quick"});
    FAIL() << "accepted --var levle3d";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--var levle3d=2: no selected suite defines levle3d under [vars] (defined: level3d)");
  }
  ctx.var_overrides.erase("levle3d");
  EXPECT_THROW(select_checks(ctx, {"paper-fig5"}), UsageError);  // defines no level3d
}

TEST(HarnessData, CsvAndInterpolation) {
  const fs::path d = temp_dir("csv");
  write(d / "t.csv", "# source line\nt,D\n0,1\n1,3\n2,7\n");
  const Table t = read_csv(d / "t.csv");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.comments.at(0), " source line");
  EXPECT_DOUBLE_EQ(interpolate(t.column("t"), t.column("D"), 1.5), 5.0);
  EXPECT_DOUBLE_EQ(interpolate(t.column("t"), t.column("D"), -1.0), 1.0);  // clamped
  EXPECT_THROW(t.column("nope"), std::runtime_error);
}

// A run's summary.json is read as JSON, not searched as text: a nested key of the same name and a
// string holding quotes do not fool it; config.toml is read by the solvers' own parser, so the
// derived groups are the solvers' (G = mu k a / E_s, kappa_hat = kappa_B / (a^2 E_s)).
TEST(HarnessData, RunOutputsAreReadByTheirFormatsParsers) {
  const fs::path d = temp_dir("run");
  write(d / "timeseries.csv", "t,volume,area,a,b,D\n0,4.18,12.5,1,1,0\n");
  const auto p = parse_config<threed::Params>(
      "[membrane]\nelastic_modulus = 2.0\n[bending]\nmodulus = 0.1\n[flow]\nkind = \"simple_shear\"\nrate = 0.5\n", "test");
  write(d / "config.toml", to_toml(p));
  write(d / "summary.json",
        "{\"error\": \"a \\\"wall_seconds\\\": 7 in a string\", \"provenance\": {\"wall_seconds\": 99, \"version\": \"x\"},\n"
        " \"version\": \"bendcap 9.9\", \"wall_seconds\": 1.5, \"max_volume_change\": 2e-5}");
  const RunData r = load_run(d, "3d");
  EXPECT_EQ(r.version, "bendcap 9.9");
  EXPECT_EQ(r.solver_wall_seconds, 1.5);
  EXPECT_EQ(r.max_volume_change, 2e-5);
  EXPECT_DOUBLE_EQ(derived_groups(r.params).capillary_G, 0.25);
  EXPECT_DOUBLE_EQ(derived_groups(r.params).kappa_hat, 0.05);
  write(d / "summary.json", "{\"version\": ");
  EXPECT_THROW((void)load_run(d, "3d"), std::runtime_error);
}

// window_mean: trapezoidal over [t1 - window, t1]; a tank-treading frequency (0 until measured)
// only over the part after its last 0, NaN where it is not measured at t1.
TEST(HarnessData, WindowMeansSkipTheRowsBeforeAFrequencyIsMeasured) {
  RunData r;
  r.series.header = {"t", "D_xy", "tt_frequency"};
  r.series.columns["t"] = {0.0, 0.5, 1.0, 1.5, 2.0};
  r.series.columns["D_xy"] = {0.0, 0.1, 0.2, 0.3, 0.4};
  r.series.columns["tt_frequency"] = {0.0, 0.0, 0.0, 0.8, 0.9};
  EXPECT_NEAR(window_mean(r, "D_xy", 1.0, 2.0), 0.3, 1e-15);            // linear: the midpoint value
  EXPECT_NEAR(window_mean(r, "tt_frequency", 1.0, 2.0), 0.85, 1e-15);   // over [1.5, 2], not [1, 2]
  EXPECT_NEAR(window_mean(r, "tt_frequency", 0.25, 2.0), 0.875, 1e-15); // a window inside the measured part
  EXPECT_TRUE(std::isnan(window_mean(r, "tt_frequency", 1.0, 1.0)));    // not measured yet at t = 1
  EXPECT_NEAR(window_mean(r, "tt_frequency", 1.0, 1.5), 0.8, 1e-15);    // measured at the last row only
}

TEST(HarnessVerdict, ToleranceIsInclusiveAndNanIsAnError) {
  EXPECT_EQ(verdict_of(0.01, 0.01), "pass");
  EXPECT_EQ(verdict_of(0.0100001, 0.01), "FAIL");
  EXPECT_EQ(verdict_of(std::nan(""), 0.01), "error");
}

TEST(HarnessTheory, RatesMatchTheirClosedForms) {
  EXPECT_NEAR(drop_l2_rate(1.0, 1.0, 1.0, 1.0), 16.0 / 35.0, 1e-15);
  EXPECT_NEAR(bending_rate(2, 1.0, 1.0, 1.0, 1.0), 72.0 / 35.0, 1e-15);
  EXPECT_NEAR(bending_rate(2, 5.0, 1.0, 1.0, 1.0), 344.0 / 481.0, 1e-15);
  EXPECT_NEAR(bending_rate(3, 1.0, 1.0, 1.0, 1.0), 8.0, 1e-14);
  EXPECT_NEAR(bending_rate(4, 1.0, 1.0, 1.0, 1.0), 13320.0 / 693.0, 1e-14);
  // At lambda = 1 the general form reduces to (l-1) l (l+1)(l+2)(2l^2+2l-3) / ((2l-1)(2l+1)(2l+3)).
  for (int l = 2; l <= 8; ++l) {
    const double L = l, reduced = (L - 1) * L * (L + 1) * (L + 2) * (2 * L * L + 2 * L - 3) / ((2 * L - 1) * (2 * L + 1) * (2 * L + 3));
    EXPECT_NEAR(lamb_bending_rate(l, 1.0) / reduced, 1.0, 1e-14) << "l = " << l;
  }
  // Units: kappa_B / (mu a^3).
  EXPECT_NEAR(bending_rate(3, 1.0, 2.0, 4.0, 0.5), 8.0 * 2.0 / (4.0 * 0.125), 1e-13);
  EXPECT_NEAR(small_deformation_D(1.0, 1.0, 1.0, 200.0, 0.0), 0.03125, 1e-15);
  // kappa_hat = 0.0375: D / G = 125/38 (docs/small_deformation_bending.md's table).
  EXPECT_NEAR(small_deformation_D(1.0, 1.0, 1.0, 200.0, 7.5), 0.005 * 125.0 / 38.0, 1e-15);
}

// A synthetic run directory with D = D0 exp(-s t): the rate check recovers s exactly and a
// deliberately wrong theory fails.
TEST(HarnessRate, FitRecoversASyntheticDecayRate) {
  const fs::path d = temp_dir("rate");
  const double s = 16.0 / 35.0;  // the drop rate at lambda = 1, gamma = mu = a = 1
  std::string ts = "t,volume,area,a,b,D\n";
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.05 * i;
    ts += csv_number(t) + ",4.18879,12.566,1,1," + csv_number(1e-3 * std::exp(-s * t)) + "\n";
  }
  write_run(d / "run", ts, "[fluid]\nviscosity = 1.0\nviscosity_ratio = 1.0\n[membrane]\nsurface_tension = 1.0\n");
  Check c = synthetic_check("rate", d);
  c.options.insert("theory", "drop_l2");
  c.runs.push_back({"r", "axisym", d / "case.toml", {}});
  c.metrics.push_back({"rel_error_rate", "", 1e-5, "synthetic"});
  const std::map<std::string, RunOutcome> outcomes{{c.runs[0].key(), finished(d / "run")}};
  const EvalContext ctx{&outcomes, false, ""};
  CheckResult r = evaluate_check(c, ctx);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_LT(r.metrics.at(0).value, 1e-12);
  EXPECT_FALSE(r.failed());
  c.options.insert_or_assign("theory", "bending_l2");  // kappa_B = 0: theory rate 0, error infinite
  r = evaluate_check(c, ctx);
  EXPECT_TRUE(r.failed());
}

// Two synthetic shear runs to t = 4, D_xy = D_end (1 - e^{-4t}) settling to 0.30 (kappa_hat = 0,
// label k0) and 0.25 (kappa_hat = 0.01, label k0.01), as runs of the family check c.
std::map<std::string, RunOutcome> settling_shear_runs(const fs::path& d, Check& c) {
  std::map<std::string, RunOutcome> outcomes;
  for (const auto& [label, D_end, kappa_B] : {std::tuple{"k0", 0.30, 0.0}, std::tuple{"k0.01", 0.25, 0.2}}) {
    std::string ts = "t,volume,area,a,b,D,D_xy,theta_xy\n";
    for (int i = 0; i <= 40; ++i) {
      const double t = 0.1 * i;
      ts += csv_number(t) + ",4.18879,12.566,1,1,0," + csv_number(D_end * (1.0 - std::exp(-4.0 * t))) + ",30\n";
    }
    write_run(d / label, ts, "[membrane]\nelastic_modulus = 20.0\n[bending]\nmodulus = " + csv_number(kappa_B) + "\n");
    c.runs.push_back({label, "3d", d / (std::string(label) + ".toml"), {}});
    outcomes.emplace(c.runs.back().key(), finished(d / label));
  }
  return outcomes;
}

// The family check finds the settling runs stationary and ordered, 0.05 apart at most; listed the
// other way round they violate the expected decrease by 0.05.
TEST(HarnessFamily, StationarityAndOrderOfTheFinalValues) {
  const fs::path d = temp_dir("family");
  Check c = synthetic_check("family", d, {"D_xy"});
  const std::map<std::string, RunOutcome> outcomes = settling_shear_runs(d, c);
  c.metrics.push_back({"final_drift", "k0", 1e-3, "synthetic"});
  c.metrics.push_back({"monotone_violation", "", 0.0, "synthetic"});
  c.metrics.push_back({"max_difference", "k0.01", 0.06, "synthetic"});
  const EvalContext ctx{&outcomes, false, ""};
  CheckResult r = evaluate_check(c, ctx);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_LT(r.metrics.at(0).value, 1e-3);  // 0.3 (e^-12 - e^-16) over the last unit of t
  EXPECT_EQ(r.metrics.at(1).value, 0.0);
  EXPECT_NEAR(r.metrics.at(2).value, 0.05 * (1.0 - std::exp(-16.0)), 1e-12);  // at the last row, t = 4
  EXPECT_FALSE(r.failed());
  std::swap(c.runs[0], c.runs[1]);
  r = evaluate_check(c, ctx);
  EXPECT_NEAR(r.metrics.at(1).value, 0.05, 1e-6);  // final means: within 0.05 e^-12 of the plateaus
  EXPECT_TRUE(r.failed());
  c.options.insert("order_at", 0.5);  // the values at t = 0.5 instead of the final means
  r = evaluate_check(c, ctx);
  EXPECT_NEAR(r.metrics.at(1).value, 0.05 * (1.0 - std::exp(-2.0)), 1e-12);
  c.options.insert_or_assign("order_at", 5.0);  // past the runs' end (t = 4)
  EXPECT_FALSE(evaluate_check(c, ctx).error.empty());
}

// window_end = 2 (drift_window 1): the drift is |c(2) - c(1)| = 0.3 (e^-4 - e^-8), the final values
// the means over [1, 2], D_end (1 - (e^-4 - e^-8) / 4) (linear between rows 0.1 apart: within 2e-4).
TEST(HarnessFamily, WindowEndTakesTheFinalValuesOverTheWindowEndingThere) {
  const fs::path d = temp_dir("family_window");
  Check c = synthetic_check("family", d, {"D_xy"});
  const std::map<std::string, RunOutcome> outcomes = settling_shear_runs(d, c);
  c.options.insert("window_end", 2.0);
  c.metrics.push_back({"final_drift", "k0", 1e-3, "synthetic"});
  const EvalContext ctx{&outcomes, false, ""};
  CheckResult r = evaluate_check(c, ctx);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_NEAR(r.metrics.at(0).value, 0.3 * (std::exp(-4.0) - std::exp(-8.0)), 1e-12);  // rows at t = 1, 2
  EXPECT_TRUE(r.failed());  // 5.4e-3: not yet stationary at t = 2
  ASSERT_FALSE(r.tables.empty());
  const double mean = 0.3 * (1.0 - (std::exp(-4.0) - std::exp(-8.0)) / 4.0);
  EXPECT_NEAR(std::stod(r.tables.front().rows.front().back()), mean, 2e-4);
  c.options.insert_or_assign("window_end", 5.0);  // past the runs' end (t = 4)
  EXPECT_FALSE(evaluate_check(c, ctx).error.empty());
}

// A synthetic loads snapshot: tau_xy = 0.5 - cos(2 (theta - 30)), q_s = 2 sin(2 theta); the tips at
// theta_xy = 30 degrees. min_near_tip sees the -0.5 at the tips, log_magnitude_ratio |log10(2 / 1.5)|.
TEST(HarnessProfile, ExtremesNearTheTipsAndMagnitudeRatio) {
  const fs::path d = temp_dir("profile");
  Check c = synthetic_check("profile", d, {"tau_xy", "q_s"});
  toml::array ratio;
  ratio.push_back("q_s"), ratio.push_back("tau_xy");
  c.options.insert("ratio", ratio);
  write_run(d / "run", "t,volume,area,a,b,D,D_xy,theta_xy\n0,4.18879,12.566,1,1,0,0,30\n3,4.18879,12.566,1,1,0,0.2,30\n",
            "[membrane]\nelastic_modulus = 5.0\n");
  std::string loads = "theta,x,y,tau_xy,tau_z,q_s\n";
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < 72; ++k) {
    const double theta = 5.0 * k, r = theta * pi / 180.0;
    loads += csv_number(theta) + ",0,0," + csv_number(0.5 - std::cos(2.0 * (r - pi / 6.0))) + ",0," +
             csv_number(2.0 * std::sin(2.0 * r)) + "\n";
  }
  write(d / "run" / "snapshots" / "loads_z0_t3.0000.csv", loads);
  c.runs.push_back({"run", "3d", d / "run.toml", {}});
  std::map<std::string, RunOutcome> outcomes;
  outcomes.emplace(c.runs.back().key(), finished(d / "run"));
  c.metrics.push_back({"min_near_tip", "run", 0.0, "synthetic"});
  c.metrics.push_back({"log_magnitude_ratio", "run", 0.5, "synthetic"});
  CheckResult r = evaluate_check(c, EvalContext{&outcomes, false, ""});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_NEAR(r.metrics.at(0).value, -0.5, 1e-12);           // tau_xy = 0.5 - cos(2 (theta - 30)) at the tips
  EXPECT_NEAR(r.metrics.at(1).value, std::log10(2.0 / 1.5), 1e-12);  // max |q_s| = 2, max |tau_xy| = 1.5
  EXPECT_FALSE(r.failed());
}

// A study file in dir over `case_name` (a case of data/cases/) with the given body.
fs::path write_study(const fs::path& dir, const std::string& solver, const std::string& case_name, const std::string& body) {
  const fs::path file = dir / "study.toml";
  write(file, "solver = \"" + solver + "\"\ncase = \"" + (fs::path(BENDCAP_SOURCE_DIR) / "data" / "cases" / case_name).string() +
                  "\"\n" + body);
  return file;
}

/// The value that run's overrides give `key`, NaN if none.
double set_value(const StudyRun& run, const std::string& key) {
  double value = std::nan("");
  for (const std::string& s : run.spec.sets)
    if (s.starts_with(key + "=")) value = std::stod(s.substr(key.size() + 1));
  return value;
}

TEST(HarnessStudy, AGridRunsEveryCombinationWithTheGroupsAsConfigurationKeys) {
  const fs::path dir = temp_dir("study_grid");
  const Study study = load_study(write_study(dir, "3d", "paper/fig3_sphere_G0.05.toml",
                                            "set = [\"discretization.level=1\"]\n"
                                            "[[parameter]]\nname = \"G\"\nvalues = [0.05, 0.2]\n"
                                            "[[parameter]]\nname = \"kappa_hat\"\nvalues = [0.0, 0.01, 0.04]\n"
                                            "[[parameter]]\nname = \"lambda\"\nvalues = [5]\n"),
                                 {"time.t_end=0.5"});
  ASSERT_EQ(study.runs.size(), 6u);
  EXPECT_EQ(study.runs[0].name, "G0.05-kappa_hat0.0-lambda5");  // the first parameter slowest
  EXPECT_EQ(study.runs[1].name, "G0.05-kappa_hat0.01-lambda5");
  EXPECT_EQ(study.runs[3].name, "G0.2-kappa_hat0.0-lambda5");
  const StudyRun& run = study.runs[5];  // G = 0.2, kappa_hat = 0.04: mu = k = a = 1 in the case
  EXPECT_EQ(run.values, (std::vector<std::string>{"0.2", "0.04", "5"}));
  EXPECT_DOUBLE_EQ(set_value(run, "membrane.elastic_modulus"), 5.0);  // E_s = mu k a / G
  EXPECT_NEAR(set_value(run, "bending.modulus"), 0.2, 1e-15);           // kappa_B = kappa_hat a^2 E_s
  EXPECT_EQ(set_value(run, "fluid.viscosity_ratio"), 5.0);
  EXPECT_EQ(set_value(run, "discretization.level"), 1.0);
  EXPECT_EQ(run.spec.sets.back().substr(0, 16), "bending.modulus=");  // after --set-all: the groups win
  EXPECT_EQ(study.columns, (std::vector<std::string>{"D_xy", "theta_xy", "tt_frequency_orbit"}));
}

TEST(HarnessStudy, ZipTakesTheIthValuesTogetherAndKeysAreSetAsWritten) {
  const fs::path dir = temp_dir("study_zip");
  const Study study = load_study(write_study(dir, "3d", "paper/fig3_sphere_G0.05.toml",
                                            "combine = \"zip\"\n[[parameter]]\nname = \"discretization.level\"\nvalues = [1, 2]\n"
                                            "[[parameter]]\nname = \"discretization.bending_operator\"\n"
                                            "values = [\"nodal\", \"spectral\"]\n"),
                                 {});
  ASSERT_EQ(study.runs.size(), 2u);
  EXPECT_EQ(study.runs[1].name, "level2-bending_operatorspectral");
  EXPECT_EQ(study.runs[1].spec.sets, (std::vector<std::string>{"discretization.level=2",
                                                               "discretization.bending_operator=\"spectral\""}));
}

TEST(HarnessStudy, ShippedStudiesExpand) {
  const fs::path studies = fs::path(BENDCAP_SOURCE_DIR) / "data" / "studies";
  EXPECT_EQ(load_study(studies / "capillary-G-kappa.toml", {}).runs.size(), 20u);
  const Study fig3 = load_study(studies / "paper-fig3.toml", {});
  ASSERT_EQ(fig3.runs.size(), 8u);
  EXPECT_EQ(fig3.runs[7].name, "G0.2-kappa_hat0.15");
  EXPECT_NEAR(set_value(fig3.runs[7], "bending.modulus"), 0.75, 1e-15);  // kappa_hat E_s, E_s = 5: the paper-fig3 suite's
}

TEST(HarnessStudy, BadStudiesAreUsageErrorsNamingTheProblem) {
  const fs::path dir = temp_dir("study_bad");
  const std::string G = "[[parameter]]\nname = \"G\"\nvalues = [0.05]\n";
  std::string many;  // 200 values
  for (int i = 1; i <= 200; ++i) many += (i > 1 ? ", " : "") + std::to_string(i);
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases = {
      {"3d", "paper/fig3_sphere_G0.05.toml", "colums = [\"D_xy\"]\n" + G, "unknown key \"colums\""},
      {"3d", "paper/fig3_sphere_G0.05.toml", "", "no [[parameter]] tables"},
      {"3d", "paper/fig3_sphere_G0.05.toml", "[[parameter]]\nname = \"viscosity\"\nvalues = [1]\n", "give G, kappa_hat"},
      {"3d", "paper/fig3_sphere_G0.05.toml", "[[parameter]]\nname = \"fluid.viscosty\"\nvalues = [1]\n",
       "unknown key"},
      {"3d", "paper/fig3_sphere_G0.05.toml", "[[parameter]]\nname = \"G\"\nvalues = [0.0]\n", "G must be a finite number > 0"},
      {"3d", "paper/fig3_sphere_G0.05.toml", "[[parameter]]\nname = \"G\"\nvalues = [0.1, 0.1]\n", "two runs would be named"},
      {"3d", "paper/fig3_sphere_G0.05.toml",
       "combine = \"zip\"\n" + G + "[[parameter]]\nname = \"lambda\"\nvalues = [1, 5]\n", "equal numbers of values"},
      {"3d", "paper/fig3_sphere_G0.05.toml", "[[parameter]]\nname = \"shape.kind\"\nvalues = [\"../x\"]\n",
       "cannot name a folder"},
      {"axisym", "axisym/fig2_spheroid.toml", G, "needs a flow with rate k > 0"},
      {"axisym", "axisym/fig2_spheroid.toml", "[[parameter]]\nname = \"kappa_hat\"\nvalues = [0.01]\n",
       "needs membrane.elastic_modulus > 0"},
      {"3d", "no_such_case.toml", G, "does not exist"},
      {"3d", "paper/fig3_sphere_G0.05.toml",
       "[[parameter]]\nname = \"G\"\nvalues = [" + many + "]\n[[parameter]]\nname = \"lambda\"\nvalues = [" + many + "]\n",
       "40000 runs, more than 10000"},
  };
  for (const auto& [solver, case_name, body, expected] : cases) {
    try {
      load_study(write_study(dir, solver, case_name, body), {});
      ADD_FAILURE() << "accepted: " << body;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

TEST(HarnessReport, Base64OfKnownBytes) {
  const fs::path d = temp_dir("b64");
  write(d / "x.bin", "Man");
  EXPECT_EQ(base64_file(d / "x.bin"), "TWFu");
  write(d / "y.bin", "Ma");
  EXPECT_EQ(base64_file(d / "y.bin"), "TWE=");
}

}  // namespace
}  // namespace bendcap::validation
