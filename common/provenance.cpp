#include "common/provenance.hpp"

#include <unistd.h>

#include <fstream>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "bendcap_build_info.hpp"
#include "common/cli.hpp"

namespace bendcap {
namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("model name")) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return "unknown";
}

}  // namespace

Provenance provenance() {
  Provenance p;
  p.version = version_string();
  p.git_commit = BENDCAP_GIT_COMMIT;
  p.git_dirty = BENDCAP_GIT_DIRTY;
  p.compiler = BENDCAP_COMPILER;
  p.build_type = BENDCAP_BUILD_TYPE;
  p.flags = BENDCAP_CXX_FLAGS;
#ifdef _OPENMP
  p.threads = omp_get_max_threads();
#endif
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  p.host = host;
  p.cpu = cpu_model();
  p.cpus = static_cast<int>(std::thread::hardware_concurrency());
  return p;
}

JsonObject provenance_json(const Provenance& p) {
  JsonObject j;
  j.set("version", p.version).set("git_commit", p.git_commit).set("git_dirty", p.git_dirty);
  j.set("compiler", p.compiler).set("build_type", p.build_type).set("flags", p.flags);
  j.set("threads", p.threads).set("host", p.host).set("cpu", p.cpu).set("cpus", p.cpus);
  return j;
}

}  // namespace bendcap
