#pragma once
// --resume: what a solver does with an output directory that may hold an earlier attempt of the
// same run (a requeued cluster job runs the same command line again).
//   * no directory, or an empty one: start at t = 0;
//   * DIR/checkpoint.bin of this configuration, unfinished: continue it, bit for bit;
//   * DIR/checkpoint.bin of this configuration, at t_end: nothing to do, the run is complete;
//   * DIR/last_good_checkpoint.bin: the run failed a check (numerical trouble); not rerun;
//   * DIR/config.toml of this configuration and no checkpoint (killed before its first one):
//     start at t = 0 over it;
//   * anything else (another configuration, files that are no bendcap run): refused.
// "This configuration" is the resolved configuration, compared key by key (config_differences).

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "common/cli.hpp"
#include "common/config.hpp"
#include "common/parameters.hpp"

namespace bendcap {

struct ResumePlan {
  enum class Action { start, start_over, continue_checkpoint, complete, failed };
  Action action = Action::start;
  std::filesystem::path checkpoint;  ///< continue_checkpoint: DIR/checkpoint.bin
  std::string why;                   ///< complete, failed: what the directory holds
};

/// The keys in which a configuration bendcap wrote (its text, and the file it came from) differs
/// from this run's; ConfigError when it cannot be read.
using SavedConfigDifferences =
    std::function<std::vector<ConfigDifference>(std::string_view text, const std::string& source)>;

/// The plan for `out` and a run of `solver` with the time parameters `time`. OutputError when the
/// directory holds something else: another configuration (the first key that differs named) or
/// files of no bendcap run.
ResumePlan plan_resume(const std::filesystem::path& out, SolverKind solver, const TimeParams& time,
                       const SavedConfigDifferences& differences);

/// The same for the configuration `params` (from CONFIG and the overrides).
template <SolverParams P>
ResumePlan plan_resume(const std::filesystem::path& out, const P& params) {
  return plan_resume(out, P::solver, params.time, [&params](std::string_view text, const std::string& source) {
    return config_differences(parse_saved_config<P>(text, source), params);
  });
}

}  // namespace bendcap
