// bendcap-validate: runs validation suites (data/suites/*.toml) through the solver binaries and
// writes OUT/report.html, OUT/report.md, OUT/validation.md, OUT/results.json, OUT/figures/ and OUT/runs/ (raw outputs).
// Exit codes: 0 every check passes, 1 a check fails (or a run fails, or the figures cannot be
// drawn), 2 bad usage.
// With --study FILE (validation/study.hpp) it runs a parameter study instead and writes
// OUT/study.csv, OUT/study.json, OUT/report.md and OUT/figures/; exit 0 when every run is complete,
// 1 when one is not (failed, interrupted) or the figures cannot be drawn, 2 bad usage.
// With --engine slurm (validation/slurm_engine.hpp) it submits the runs of the suites or the study
// and a job that collects them (--collect: the same report or table from the run folders), and
// exits: 0 submitted, 1 sbatch failed, 2 bad usage.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "common/cli.hpp"
#include "common/output.hpp"
#include "validation/checks.hpp"
#include "validation/pair_case.hpp"
#include "validation/report.hpp"
#include "validation/slurm_engine.hpp"
#include "validation/study_table.hpp"

namespace fs = std::filesystem;
using namespace bendcap::validation;

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

void print_list(const SuiteContext& ctx) {
  for (const std::string& s : list_suites(ctx)) {
    std::printf("suite %s:\n", s.c_str());
    for (const Check& c : load_suite(ctx, s)) std::printf("  %-28s %-9s %s\n", c.name.c_str(), c.kind.c_str(), c.title.c_str());
  }
}

// The checks' tables as aligned text (--tables).
void print_tables(const std::vector<CheckResult>& results) {
  for (const CheckResult& c : results)
    for (const TextTable& t : c.tables) {
      std::printf("\n%s: %s\n", c.name.c_str(), t.caption.c_str());
      std::vector<size_t> width(t.header.size(), 0);
      const auto cells = [](const std::string& s) {  // UTF-8 aware column width
        size_t n = 0;
        for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
        return n;
      };
      for (size_t i = 0; i < t.header.size(); ++i) width[i] = cells(t.header[i]);
      for (const auto& r : t.rows)
        for (size_t i = 0; i < r.size() && i < width.size(); ++i) width[i] = std::max(width[i], cells(r[i]));
      const auto line = [&](const std::vector<std::string>& r) {
        for (size_t i = 0; i < r.size() && i < width.size(); ++i)
          std::printf("  %s%*s", r[i].c_str(), static_cast<int>(width[i] - cells(r[i])), "");
        std::printf("\n");
      };
      line(t.header);
      for (const auto& r : t.rows) line(r);
    }
}

void print_summary(const std::vector<CheckResult>& results) {
  std::printf("\n%-28s %-10s %-22s %12s %12s  %s\n", "check", "run", "metric", "value", "tolerance", "verdict");
  for (const CheckResult& c : results) {
    for (const MetricResult& m : c.metrics)
      std::printf("%-28s %-10s %-22s %12s %12s  %s\n", c.name.c_str(), m.run.c_str(), m.name.c_str(), fmt(m.value, 4).c_str(),
                  fmt(m.tolerance, 3).c_str(), m.verdict.c_str());
    if (!c.error.empty()) std::printf("  %s: %s\n", c.name.c_str(), c.error.c_str());
  }
}

/// The harness's output directory, locked for this invocation's whole life (beside the lock of
/// each run directory under runs/): a second harness with the same --out exits 2 naming the holder.
std::optional<bendcap::OutputDirLock> prepare_out(const fs::path& out) {
  try {
    fs::create_directories(out);
    std::optional<bendcap::OutputDirLock> lock;
    lock.emplace(out);
    fs::create_directories(out / "runs");
    fs::remove_all(out / "figures");
    fs::create_directories(out / "figures");
    return lock;
  } catch (const bendcap::OutputError& e) {
    std::cerr << "error: " << e.what() << '\n';
  } catch (const fs::filesystem_error& e) {
    std::cerr << "error: cannot prepare output directory " << out << ": " << e.what() << '\n';
  }
  return std::nullopt;
}

/// The selection of suites as the collecting job repeats it (suite files by absolute path).
std::vector<std::string> suite_arguments(const std::vector<std::string>& selectors, const std::vector<std::string>& vars) {
  std::vector<std::string> args;
  for (const std::string& sel : selectors)
    args.insert(args.end(), {"--suite", sel.ends_with(".toml") ? fs::absolute(sel).string() : sel});
  for (const std::string& v : vars) args.insert(args.end(), {"--var", v});
  return args;
}

/// This harness's command line that collects what Slurm's jobs ran: the same selection and
/// overrides, --collect, and the places (absolute paths: the job may start anywhere).
std::vector<std::string> collect_command(const std::vector<std::string>& selection, const std::vector<std::string>& set_all,
                                         const std::vector<std::string>& places) {
  std::vector<std::string> command{fs::canonical("/proc/self/exe").string()};
  command.insert(command.end(), selection.begin(), selection.end());
  for (const std::string& v : set_all) command.insert(command.end(), {"--set-all", v});
  command.insert(command.end(), {"--collect", "--quiet"});
  command.insert(command.end(), places.begin(), places.end());
  return command;
}

/// A study's runs with their folder names.
std::vector<std::pair<RunSpec, std::string>> study_runs(const Study& study) {
  std::vector<std::pair<RunSpec, std::string>> runs;
  for (const StudyRun& r : study.runs) runs.emplace_back(r.spec, r.name);
  return runs;
}

/// --engine slurm: submits the runs and the collecting job (the harness's own command line with
/// --collect), and says how to follow them. The output directory is checked, not held: the
/// collecting job takes it.
int submit(const std::vector<std::pair<RunSpec, std::string>>& runs, const RunnerOptions& runner, const SlurmOptions& slurm,
           const std::vector<std::string>& collect_command, const fs::path& out) {
  if (!prepare_out(out)) return 2;
  try {
    const SlurmSubmission s = submit_to_slurm(runs, runner, slurm, collect_command, out);
    std::printf("bendcap-validate: %zu of %zu runs submitted to Slurm%s; collecting job %s writes the report into %s\n",
                s.submitted.size(), runs.size(), s.array_job.empty() ? "" : (" as job array " + s.array_job).c_str(),
                s.collect_job.c_str(), out.c_str());
    std::printf("  follow with: squeue -j %s%s; submit the same command again to continue runs that did not complete\n",
                s.array_job.empty() ? "" : (s.array_job + ",").c_str(), s.collect_job.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}

/// --study: expands, runs (resumably; not with --collect) and tabulates a study.
int run_study(const Study& study, const fs::path& out, const RunnerOptions& runner, ReportInfo info,
              const std::string& python, const fs::path& script, bool collect_only) {
  const auto lock = prepare_out(out);
  if (!lock) return 2;
  const auto runs = study_runs(study);
  if (runner.verbose)
    std::printf("bendcap-validate: study %s, %zu runs, %d at a time, into %s\n", study.name.c_str(), runs.size(),
                runner.jobs, out.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  if (!collect_only) run_all(runs, runner);
  info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<StudyRow> rows = collect_study(study, runner.runs_dir);
  const std::vector<Figure> figures = study_figures(study, rows);
  std::string figure_problem;
  try {
    write_study_csv(out / "study.csv", study, rows);
    write_study_json(out / "study.json", study, rows, info);
    write_figure_data(out / "figures" / "figures.json", figures);
    figure_problem = render_figures(python, script, out / "figures" / "figures.json");
    write_study_markdown(out / "report.md", study, rows, info, figures, figure_problem);
  } catch (const std::exception& e) {
    std::cerr << "error: writing the study's table: " << e.what() << '\n';
    return 1;
  }
  const auto complete = std::count_if(rows.begin(), rows.end(), [](const StudyRow& r) { return r.status == "complete"; });
  std::printf("study %s: %ld of %zu runs complete (%.1f s). Table: %s\n", study.name.c_str(), long(complete), rows.size(),
              info.wall_seconds, (out / "study.csv").c_str());
  for (const StudyRow& r : rows)
    if (r.status != "complete") std::printf("  %s: %s%s\n", r.name.c_str(), r.status.c_str(), r.problem.empty() ? "" : (" (" + r.problem + ")").c_str());
  if (!figure_problem.empty()) std::fprintf(stderr, "error: %s\n  the report has no figures\n", figure_problem.c_str());
  return complete == long(rows.size()) && figure_problem.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> selectors, vars, set_all;
  fs::path out = "runs/validation";
  fs::path bin_dir = fs::path(argv[0]).parent_path();
  // Installed (PREFIX/bin/bendcap-validate): data and scripts in PREFIX/share/bendcap; built: the
  // source tree it was built from.
  const fs::path share = bin_dir / ".." / "share" / "bendcap";
  const bool installed = fs::is_directory(share / "data");
  fs::path data_dir = installed ? share / "data" : fs::path(BENDCAP_SOURCE_DIR) / "data";
  fs::path script = installed ? share / "scripts" / "plot_figures.py"
                              : fs::path(BENDCAP_SOURCE_DIR) / "validation" / "scripts" / "plot_figures.py";
  std::string python = "/usr/bin/python3";  // Debian's python3 has python3-matplotlib
  int jobs = 1;
  bool list = false, regenerate = false, quiet = false, tables = false;

  CLI::App app{"Runs bendcap validation suites and writes a report (report.html, report.md, results.json)",
               "bendcap-validate"};
  auto* suite_option =
      app.add_option("--suite", selectors, "Suite name (data/suites/NAME.toml), suite file, or check name; repeatable (default: quick)")
          ->type_name("NAME")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  PairRequest pair;
  auto* pair_option = app.add_option("--pair", pair.case_file,
                                     "Compare the two solvers on this case file (any path) instead of running suites: the "
                                     "axisymmetric run is the reference (default --out runs/pair-NAME)")
                          ->type_name("CASE")
                          ->excludes(suite_option);
  fs::path study_file;
  app.add_option("--study", study_file,
                 "Run the parameter study in FILE (e.g. data/studies/paper-fig3.toml) instead of suites: a table of "
                 "every run (default --out runs/study-NAME); complete runs are kept, unfinished ones continued")
      ->type_name("FILE")
      ->excludes(suite_option)
      ->excludes(pair_option);
  std::string engine = "local";
  SlurmOptions slurm;
  bool collect_only = false;
  app.add_option("--engine", engine, "local (default): run here, --jobs at a time; slurm: submit the runs as a job array "
                                     "and a job that collects the report when they end, then exit")
      ->check(CLI::IsMember({"local", "slurm"}));
  app.add_option("--partition", slurm.partition, "With --engine slurm: sbatch --partition");
  app.add_option("--time", slurm.time, "With --engine slurm: sbatch --time of each run and of the collecting job");
  app.add_option("--cpus-per-task", slurm.cpus_per_task, "With --engine slurm: sbatch --cpus-per-task of each run (its threads)")
      ->check(CLI::Range(1, 256));
  app.add_flag("--collect", collect_only, "Run nothing: read the run folders under OUT/runs (as Slurm's jobs left them) "
                                          "and write the report or study table");
  app.add_option("--set", pair.sets, "With --pair: an override for both runs (repeatable)")
      ->type_name("SECTION.KEY=VALUE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->needs(pair_option);
  app.add_option("--level3d", pair.level3d, "With --pair: the 3D run's discretization.level (default 3)")
      ->check(CLI::Range(0, 5))
      ->needs(pair_option);
  app.add_option("--elements", pair.elements, "With --pair: the axisymmetric run's discretization.elements (default 64)")
      ->check(CLI::Range(8, 4096))
      ->needs(pair_option);
  app.add_option("--times", pair.times, "With --pair: comparison times, e.g. 0.25,0.5,0.75 (default t_end/3, 2 t_end/3, t_end)")
      ->delimiter(',')
      ->type_name("T1,T2,...")
      ->needs(pair_option);
  app.add_option("--out", out, "Output directory (default runs/validation)")->type_name("DIR");
  app.add_option("--jobs", jobs, "Solver runs at a time (default 1)")->check(CLI::Range(1, 64));
  app.add_option("--var", vars, "Override a suite [vars] value, e.g. --var level3d=3 (repeatable)")
      ->type_name("NAME=VALUE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--set-all", set_all, "Append an override to every solver run, e.g. --set-all time.t_end=0.05 (smoke tests)")
      ->type_name("SECTION.KEY=VALUE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--list", list, "List the suites and their checks, run nothing");
  app.add_flag("--regenerate-golden", regenerate, "Rewrite data/golden/ files of the selected golden checks from this run");
  app.add_flag("--quiet", quiet, "Print only the summary table");
  app.add_flag("--tables", tables, "Also print every check's tables (e.g. the figure-2 comparison)");
  app.add_option("--bin-dir", bin_dir, "Where bendcap-axisym and bendcap-3d are (default: beside this program)");
  app.add_option("--data-dir", data_dir, "The data/ folder (cases/, suites/, reference/, golden/)");
  app.add_option("--python", python, "python3 with matplotlib for the figures (default /usr/bin/python3)");
  app.set_version_flag("--version", bendcap::version_string());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const bool pairing = !pair.case_file.empty();
  const bool studying = !study_file.empty();
  if (selectors.empty() && !pairing && !studying) selectors = {"quick"};
  if (pairing && app.count("--out") == 0) out = fs::path("runs") / ("pair-" + pair.case_file.stem().string());

  SuiteContext ctx;
  ctx.data_dir = data_dir;
  ctx.set_all = set_all;
  ctx.regenerate_golden = regenerate;
  for (const std::string& v : vars) {
    const size_t eq = v.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "error: --var expects NAME=VALUE (got \"" << v << "\")\n";
      return 2;
    }
    ctx.var_overrides[v.substr(0, eq)] = v.substr(eq + 1);
  }
  ReportInfo info;
  info.provenance = bendcap::provenance();
  for (int i = 0; i < argc; ++i) info.command += (i ? " " : "") + std::string(argv[i]);
  info.selectors = selectors;
  info.started_utc = utc_now();
  info.jobs = jobs;

  std::vector<Check> checks;
  std::optional<Study> study;
  try {
    if (list) {
      print_list(ctx);
      return 0;
    }
    if (studying)
      study = load_study(study_file, set_all);
    else
      checks = pairing ? std::vector<Check>{pair_check_for_case(pair, data_dir)} : select_checks(ctx, selectors);
    for (const char* bin : {"bendcap-axisym", "bendcap-3d"})
      if (!fs::exists(bin_dir / bin)) throw UsageError("no solver binary " + (bin_dir / bin).string() + " (use --bin-dir)");
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  if (study && app.count("--out") == 0) out = fs::path("runs") / ("study-" + study->name);
  // Slurm runs and what collects them start every run with --resume (a requeued task continues).
  const bool slurm_engine = engine == "slurm";
  const RunnerOptions runner{slurm_engine ? fs::absolute(bin_dir) : bin_dir, (slurm_engine ? fs::absolute(out) : out) / "runs",
                             jobs, !quiet, study || slurm_engine || collect_only};
  if (slurm_engine) {
    if (pairing) {
      std::cerr << "error: --engine slurm runs suites and studies; run --pair here\n";
      return 2;
    }
    const std::vector<std::string> collect = collect_command(
        study ? std::vector<std::string>{"--study", fs::absolute(study_file).string()} : suite_arguments(selectors, vars),
        set_all, {"--out", fs::absolute(out).string(), "--bin-dir", fs::absolute(bin_dir).string(), "--data-dir",
                  fs::absolute(data_dir).string(), "--python", python});
    return submit(study ? study_runs(*study) : distinct_runs(checks), runner, slurm, collect, fs::absolute(out));
  }
  if (study) return run_study(*study, out, runner, info, python, script, collect_only);

  const auto t0 = std::chrono::steady_clock::now();
  const auto lock = prepare_out(out);
  if (!lock) return 2;
  const auto runs = distinct_runs(checks);
  if (!quiet) std::printf("bendcap-validate: %zu checks, %zu solver runs, %d at a time, into %s\n", checks.size(), runs.size(), jobs, out.c_str());
  std::map<std::string, RunOutcome> outcomes;
  if (collect_only)
    for (const auto& [spec, name] : runs) outcomes[spec.key()] = outcome_of_folder(spec, name, runner);
  else
    outcomes = run_all(runs, runner);

  EvalContext ectx{&outcomes, regenerate, info.command};
  std::vector<CheckResult> results;
  for (const Check& c : checks) results.push_back(evaluate_check(c, ectx));
  info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string figure_problem;
  try {
    write_results_json(out / "results.json", info, results);
    write_figure_data(out / "figures" / "figures.json", results);
    figure_problem = render_figures(python, script, out / "figures" / "figures.json");
    write_markdown(out / "report.md", info, results, figure_problem);
    write_docs_page(out / "validation.md", info, results);
    write_html(out / "report.html", info, results, out / "figures", figure_problem);
  } catch (const std::exception& e) {
    std::cerr << "error: writing the report: " << e.what() << '\n';
    return 1;
  }
  if (tables) print_tables(results);
  print_summary(results);
  int failed = 0;
  for (const CheckResult& c : results) failed += c.failed() ? 1 : 0;
  std::printf("\n%s: %zu of %zu checks pass (%.1f s). Report: %s\n", failed ? "FAIL" : "PASS", results.size() - failed,
              results.size(), info.wall_seconds, (out / "report.html").c_str());
  if (!figure_problem.empty()) {
    std::fprintf(stderr, "error: %s\n  the report has no figures\n", figure_problem.c_str());
    return 1;
  }
  return failed ? 1 : 0;
}
