// libFuzzer target over the configuration reader: TOML parsing, the schema, every range and
// combination check (common/config.cpp, common/config_validate.cpp), for both solvers.
//
// Property checked beyond "no crash, no hang, no sanitizer report": every input either is refused
// with a ConfigError or resolves to parameters whose written form (to_toml, what checkpoints and
// summaries record) reads back to the same parameters, with no restart conflict between the two.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/checkpoint.hpp"
#include "common/config.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "config_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bendcap;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const SolverKind solver : {SolverKind::axisym, SolverKind::threed}) {
    RunParams p;
    try {
      p = parse_config(text, "fuzz-input", {}, solver);
    } catch (const ConfigError&) {
      continue;  // refused with a message: the expected outcome for most inputs
    }
    const std::string written = to_toml(p);
    try {
      const RunParams again = parse_config(written, "to_toml", {}, solver);
      if (to_toml(again) != written) fail("to_toml does not read back to itself", written);
      if (!restart_conflicts(p, again).empty()) fail("a configuration conflicts with its own written form", written);
    } catch (const ConfigError& e) {
      fail("to_toml of accepted parameters is refused", std::string(e.what()) + "\n" + written);
    }
  }
  return 0;
}
