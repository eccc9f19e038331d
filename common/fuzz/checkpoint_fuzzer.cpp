// libFuzzer target over the checkpoint reader (common/checkpoint.cpp) and what a restart does
// with an accepted checkpoint first: read its configuration back.
//
// Each input is read twice: as it is (the header and its checksum guard it), and restamped, with
// the payload line made to fit whatever follows it, so that mutations of the payload reach every
// field check behind the checksum. Any input must end in a CheckpointError or a checkpoint whose
// configuration is accepted or refused with a ConfigError; nothing else may escape.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "axisym/config.hpp"
#include "common/checkpoint.hpp"
#include "common/config.hpp"
#include "threed/config.hpp"

namespace {

void read_as_a_restart_would(const std::string& bytes) {
  using namespace bendcap;
  RunCheckpoint c;
  try {
    c = parse_checkpoint(bytes, "fuzz-input");
  } catch (const CheckpointError&) {
    return;
  }
  if (c.state.size() == 0 || c.dt <= 0.0 || c.step < 0) {
    std::fprintf(stderr, "checkpoint_fuzzer: accepted a checkpoint with step %ld, dt %g, %ld state entries\n", c.step,
                 c.dt, static_cast<long>(c.state.size()));
    std::abort();
  }
  try {
    if (c.solver == SolverKind::axisym)
      (void)parse_saved_config<axisym::Params>(c.config_toml, "fuzz-input:config");
    else
      (void)parse_saved_config<threed::Params>(c.config_toml, "fuzz-input:config");
  } catch (const ConfigError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  read_as_a_restart_would(bytes);
  read_as_a_restart_would(bendcap::restamped_checkpoint(bytes));
  return 0;
}
