// Tests of common/provenance: what a summary.json or results.json says produced it.

#include "common/provenance.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

#include "common/cli.hpp"

namespace bendcap {
namespace {

TEST(Provenance, NamesTheVersionTheBuildAndTheMachine) {
  const Provenance p = provenance();
  EXPECT_EQ(p.version, version_string());
  // A git checkout (CI clones one) gives the 40-hex commit; a source tarball says "unknown".
  const bool hex = p.git_commit.size() == 40 &&
                   std::all_of(p.git_commit.begin(), p.git_commit.end(), [](unsigned char c) { return std::isxdigit(c); });
  EXPECT_TRUE(hex || p.git_commit == "unknown") << p.git_commit;
  EXPECT_FALSE(p.compiler.empty());
  EXPECT_FALSE(p.build_type.empty());
  EXPECT_GE(p.threads, 1);
  EXPECT_GE(p.cpus, 1);
  EXPECT_FALSE(p.host.empty());
  const std::string json = json_text(provenance_json(p), -1);
  for (const char* key : {"version", "git_commit", "git_dirty", "compiler", "build_type", "flags", "threads", "host",
                          "cpu", "cpus"})
    EXPECT_NE(json.find("\"" + std::string(key) + "\":"), std::string::npos) << key << " in " << json;
}

}  // namespace
}  // namespace bendcap
