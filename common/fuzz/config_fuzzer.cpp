// libFuzzer target over the configuration reader: TOML parsing, the schema, every range and
// combination check (common/config.cpp, common/config_validate.cpp, axisym/config.cpp,
// threed/config.cpp), for both solvers.
//
// Property checked beyond "no crash, no hang, no sanitizer report": every input either is refused
// with a ConfigError or resolves to parameters whose written form (to_toml, what checkpoints and
// summaries record) reads back to the same parameters (no key differs between the two).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "axisym/config.hpp"
#include "common/config.hpp"
#include "threed/config.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "config_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

/// The input read as a configuration of the solver whose parameters are P: refused with a
/// message, or accepted and written back to the same parameters.
template <class P>
void read_and_write_back(std::string_view text) {
  using namespace bendcap;
  P p;
  try {
    p = parse_config<P>(text, "fuzz-input");
  } catch (const ConfigError&) {
    return;  // refused with a message: the expected outcome for most inputs
  }
  const std::string written = to_toml(p);
  try {
    const P again = parse_config<P>(written, "to_toml");
    if (to_toml(again) != written) fail("to_toml does not read back to itself", written);
    if (!config_differences(p, again).empty()) fail("a configuration differs from its own written form", written);
  } catch (const ConfigError& e) {
    fail("to_toml of accepted parameters is refused", std::string(e.what()) + "\n" + written);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  read_and_write_back<bendcap::axisym::Params>(text);
  read_and_write_back<bendcap::threed::Params>(text);
  return 0;
}
