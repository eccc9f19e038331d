#pragma once
// A solver binary run as a child process by the bench: the command line, the thread count, the
// wall time and summary.json of the run.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/json.hpp"

namespace bendcap {

struct SolverProcessRun {
  double seconds = 0.0;  ///< wall time of the whole process
  Json summary;          ///< its summary.json
};

/// Runs `binary` on `args` into `out` (emptied before, removed after) with `--quiet`, with
/// OMP_NUM_THREADS=1 if one_thread, else without OMP_NUM_THREADS (the default count). Throws
/// std::runtime_error when it cannot start or does not exit 0.
SolverProcessRun run_solver_process(const std::filesystem::path& binary, std::vector<std::string> args,
                                    const std::filesystem::path& out, bool one_thread);

}  // namespace bendcap
