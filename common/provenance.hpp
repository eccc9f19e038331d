#pragma once
// Provenance: what produced a result, recorded in summary.json, results.json and the report
// header. The version, the git commit of the source tree at build time (and whether its tracked
// files differed from it), the compiler, build type and flags; at run time the OpenMP thread
// count, the host and its processor.

#include <string>

#include "common/json.hpp"

namespace bendcap {

struct Provenance {
  std::string version;     ///< "bendcap X.Y.Z"
  std::string git_commit;  ///< the commit built, or "unknown" outside a git checkout
  bool git_dirty = false;  ///< the build's tracked files differed from that commit
  std::string compiler;    ///< e.g. "GNU 12.2.0"
  std::string build_type;  ///< Release, RelWithDebInfo, ...
  std::string flags;       ///< the compile flags of the build type and the code generation
  int threads = 1;         ///< OpenMP threads a parallel region gets (1 without OpenMP)
  std::string host;        ///< gethostname
  std::string cpu;         ///< the processor's model name (/proc/cpuinfo), "unknown" elsewhere
  int cpus = 0;            ///< logical processors
};

/// This process's provenance.
Provenance provenance();

/// As a JSON object with the members' names as keys.
Json provenance_json(const Provenance& p);

}  // namespace bendcap
