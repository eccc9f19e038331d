// Tests of common/cli: the command line shared by the solver binaries.

#include "common/cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace bendcap {
namespace {

/// What one call of parse_command_line gave: the result, the exit code and what it printed.
struct Parsed {
  std::optional<CommandLine> line;
  int exit_code = -1;
  std::string out;
  std::string err;
};

Parsed parse(std::vector<const char*> args) {
  args.insert(args.begin(), "bendcap-axisym");
  Parsed p;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  p.line = parse_command_line(static_cast<int>(args.size()), args.data(), "bendcap-axisym",
                              "Axisymmetric capsule solver", &p.exit_code);
  p.out = testing::internal::GetCapturedStdout();
  p.err = testing::internal::GetCapturedStderr();
  return p;
}

TEST(CommandLine, ParsesATypicalCommand) {
  const Parsed p = parse({"case.toml", "--set", "flow.rate=0.5", "--out", "runs/a", "--overwrite", "--quiet"});
  ASSERT_TRUE(p.line.has_value()) << p.err;
  EXPECT_EQ(p.line->config, "case.toml");
  EXPECT_EQ(p.line->overrides, (std::vector<std::string>{"flow.rate=0.5"}));
  EXPECT_EQ(p.line->out, "runs/a");
  EXPECT_TRUE(p.line->overwrite);
  EXPECT_TRUE(p.line->quiet);
  EXPECT_FALSE(p.line->dry_run);
  EXPECT_EQ(p.out, "");
}

TEST(CommandLine, CollectsRepeatedSetInOrderWithoutSwallowingTheConfig) {
  const Parsed p = parse({"--set", "fluid.viscosity_ratio=5", "--set", "shape.kind=sphere", "case.toml",
                          "--set=output.snapshots=[0.1,0.2]", "--out", "o"});
  ASSERT_TRUE(p.line.has_value()) << p.err;
  EXPECT_EQ(p.line->config, "case.toml");
  EXPECT_EQ(p.line->overrides, (std::vector<std::string>{"fluid.viscosity_ratio=5", "shape.kind=sphere",
                                                         "output.snapshots=[0.1,0.2]"}));
  EXPECT_FALSE(p.line->overwrite);
}

TEST(CommandLine, MissingOutIsAUsageErrorWithExitCode2) {
  const Parsed p = parse({"case.toml"});
  EXPECT_FALSE(p.line.has_value());
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("--out"), std::string::npos) << p.err;
  EXPECT_EQ(p.out, "");
}

TEST(CommandLine, DryRunNeedsNoOut) {
  const Parsed p = parse({"case.toml", "--dry-run"});
  ASSERT_TRUE(p.line.has_value()) << p.err;
  EXPECT_TRUE(p.line->dry_run);
  EXPECT_TRUE(p.line->out.empty());
}

TEST(CommandLine, MissingConfigOrUnknownOptionIsAUsageError) {
  EXPECT_EQ(parse({"--out", "o"}).exit_code, 2);
  const Parsed p = parse({"case.toml", "--out", "o", "--frobnicate"});
  EXPECT_FALSE(p.line.has_value());
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("--frobnicate"), std::string::npos) << p.err;
}

TEST(CommandLine, VersionPrintsToStdoutAndExitsZero) {
  const Parsed p = parse({"--version"});
  EXPECT_FALSE(p.line.has_value());
  EXPECT_EQ(p.exit_code, 0);
  EXPECT_EQ(p.out, version_string() + "\n");
  EXPECT_EQ(p.err, "");
}

TEST(CommandLine, HelpListsEveryOptionAndPointsToTheReadme) {
  const Parsed p = parse({"--help"});
  EXPECT_FALSE(p.line.has_value());
  EXPECT_EQ(p.exit_code, 0);
  for (const char* word : {"bendcap-axisym", "Axisymmetric capsule solver", "CONFIG", "--set", "--out",
                           "--overwrite", "--quiet", "--dry-run", "--version", "--help", "--restart", "README.md"}) {
    EXPECT_NE(p.out.find(word), std::string::npos) << word << " missing from\n" << p.out;
  }
}

TEST(CommandLine, RestartNeedsNoConfigButTakesOne) {
  const Parsed p = parse({"--restart", "runs/a/checkpoint.bin", "--set", "time.t_end=2", "--out", "runs/a"});
  ASSERT_TRUE(p.line.has_value()) << p.err;
  EXPECT_EQ(p.line->restart, "runs/a/checkpoint.bin");
  EXPECT_TRUE(p.line->config.empty());
  EXPECT_EQ(p.line->overrides, (std::vector<std::string>{"time.t_end=2"}));
  const Parsed q = parse({"case.toml", "--restart", "c.bin", "--out", "o"});
  ASSERT_TRUE(q.line.has_value()) << q.err;
  EXPECT_EQ(q.line->config, "case.toml");
  EXPECT_EQ(q.line->restart, "c.bin");
}

TEST(CommandLine, NeitherConfigNorRestartIsAUsageError) {
  const Parsed p = parse({"--out", "o"});
  EXPECT_FALSE(p.line.has_value());
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("CONFIG is required (unless --restart)"), std::string::npos) << p.err;
}

TEST(Version, IsBendcapAndADottedVersion) {
  const std::string v = version_string();
  ASSERT_TRUE(v.starts_with("bendcap ")) << v;
  EXPECT_EQ(std::count(v.begin(), v.end(), '.'), 2) << v;
}

}  // namespace
}  // namespace bendcap
