#pragma once
// The command line shared by the solver binaries:
//   PROGRAM CONFIG [--set section.key=value]... --out DIR [--overwrite] [--quiet] [--dry-run]
//   PROGRAM [CONFIG] --restart CHECKPOINT [--set section.key=value]... --out DIR [--quiet]
//   PROGRAM CONFIG [--set section.key=value]... --out DIR --resume [--quiet]   (common/resume.hpp)
// and on any run --progress-every SECONDS (the progress line's period when stderr is no terminal).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bendcap {

/// What a solver binary was asked to do.
struct CommandLine {
  std::filesystem::path config;         ///< the TOML configuration file (empty: a restart's own)
  std::filesystem::path restart;        ///< continue from this checkpoint (empty: start at t = 0)
  std::vector<std::string> overrides;   ///< "section.key=value", in command-line order
  std::filesystem::path out;            ///< the output directory (empty with --dry-run)
  bool overwrite = false;               ///< write into a non-empty output directory
  bool quiet = false;                   ///< no progress output
  bool dry_run = false;                 ///< check and print the configuration, run nothing
  bool resume = false;                  ///< continue DIR's own unfinished run, or start it (common/resume.hpp)
  /// Without a terminal, a progress line to stderr this often [s] (0: none); on a terminal the
  /// line is rewritten in place every second.
  double progress_every = 30.0;
};

/// Parses argv for a solver binary: positional CONFIG (required unless --restart), repeated
/// --set key=value, --out DIR (required unless --dry-run), --restart CHECKPOINT, --overwrite,
/// --quiet, --dry-run, --resume, --progress-every, --version, --help (CLI11).
/// `program` and `description` appear in --help, which lists every option and points to the
/// README configuration reference.
/// Returns std::nullopt when the program should exit at once with *exit_code: 0 after --help or
/// --version (printed to stdout), 2 after a usage error (printed to stderr).
std::optional<CommandLine> parse_command_line(int argc, const char* const* argv, std::string_view program,
                                              std::string_view description, int* exit_code);

/// "bendcap X.Y.Z": the BENDCAP_VERSION compile definition (a string literal) if defined, else 0.1.0.
std::string version_string();

}  // namespace bendcap
