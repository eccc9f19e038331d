#include "common/cli.hpp"

#include <iostream>

#include <CLI/CLI.hpp>

namespace bendcap {

std::string version_string() {
#ifdef BENDCAP_VERSION
  return std::string("bendcap ") + BENDCAP_VERSION;
#else
  return "bendcap 0.1.0";
#endif
}

std::optional<CommandLine> parse_command_line(int argc, const char* const* argv, std::string_view program,
                                              std::string_view description, int* exit_code) {
  CommandLine cl;
  CLI::App app{std::string(description), std::string(program)};
  app.add_option("CONFIG", cl.config, "TOML configuration file (with --restart: optional, the checkpoint's by default)")
      ->type_name("FILE");
  app.add_option("--set", cl.overrides,
                 "Override one configuration key, e.g. --set flow.rate=0.5 (repeatable)")
      ->type_name("SECTION.KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)  // one value per --set: never swallow CONFIG
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--out", cl.out, "Output directory (created if missing)")->type_name("DIR");
  app.add_option("--restart", cl.restart,
                 "Continue the run saved in CHECKPOINT (DIR/checkpoint.bin or DIR/last_good_checkpoint.bin); "
                 "--set may change time.t_end, time.volume_change_limit and output.* only")
      ->type_name("CHECKPOINT");
  auto* overwrite = app.add_flag("--overwrite", cl.overwrite, "Allow writing into a non-empty output directory");
  app.add_flag("--resume", cl.resume,
               "Continue the unfinished run in --out (its checkpoint.bin) if it is this configuration's, start it "
               "if --out is empty, exit 0 if it is complete; the same command line requeued continues a run")
      ->excludes(overwrite)
      ->excludes("--restart");
  app.add_option("--progress-every", cl.progress_every,
                 "Without a terminal: a progress line to stderr every SECONDS (default 30; 0: none)")
      ->type_name("SECONDS")
      ->check(CLI::Range(0.0, 1e6));
  app.add_flag("--quiet", cl.quiet, "Print no progress, only errors");
  app.add_flag("--dry-run", cl.dry_run,
               "Check the configuration, print it resolved, and exit without running");
  app.set_version_flag("--version", version_string(), "Print the version and exit");
  app.footer("Configuration keys, units and defaults: README.md, section \"Configuration\".");

  try {
    app.parse(argc, argv);
    if (cl.config.empty() && cl.restart.empty()) {
      throw CLI::RequiredError("CONFIG is required (unless --restart)", CLI::ExitCodes::RequiredError);
    }
    if (cl.resume && (cl.config.empty() || cl.dry_run)) {
      throw CLI::ValidationError("--resume", "needs CONFIG (the run's own configuration) and no --dry-run");
    }
    if (!cl.dry_run && cl.out.empty()) {
      throw CLI::RequiredError("--out DIR is required (unless --dry-run)", CLI::ExitCodes::RequiredError);
    }
  } catch (const CLI::ParseError& e) {  // also --help and --version, with exit code 0
    const int code = app.exit(e, std::cout, std::cerr);
    *exit_code = code == 0 ? 0 : 2;
    return std::nullopt;
  }
  return cl;
}

}  // namespace bendcap
