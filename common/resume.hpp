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
#include <string>

#include "common/cli.hpp"
#include "common/parameters.hpp"

namespace bendcap {

struct ResumePlan {
  enum class Action { start, start_over, continue_checkpoint, complete, failed };
  Action action = Action::start;
  std::filesystem::path checkpoint;  ///< continue_checkpoint: DIR/checkpoint.bin
  std::string why;                   ///< complete, failed: what the directory holds
};

/// The plan for `cli.out` and the configuration `params` (from CONFIG and the overrides).
/// OutputError when the directory holds something else: another configuration (the first key
/// that differs named) or files of no bendcap run.
ResumePlan plan_resume(const std::filesystem::path& out, const RunParams& params, SolverKind solver);

}  // namespace bendcap
