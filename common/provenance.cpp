#include "common/provenance.hpp"

#include <unistd.h>

#include <fstream>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <nlohmann/json.hpp>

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

Json provenance_json(const Provenance& p) {
  return {{"version", p.version},   {"git_commit", p.git_commit}, {"git_dirty", p.git_dirty}, {"compiler", p.compiler},
          {"build_type", p.build_type}, {"flags", p.flags},     {"threads", p.threads},     {"host", p.host},
          {"cpu", p.cpu},           {"cpus", p.cpus}};
}

}  // namespace bendcap
