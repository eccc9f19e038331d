// Tests of common/checkpoint (the file format, damage detection, restart compatibility),
// common/state_checks (NaN and volume checks in this optimised build) and the CSV continuation.

#include "common/checkpoint.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>

#include "common/config.hpp"
#include "common/output.hpp"
#include "common/state_checks.hpp"
#include "common/tests/scratch_files.hpp"

namespace bendcap {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() { return testing_support::scratch_dir("checkpoint_test"); }
using testing_support::read_all;

/// A checkpoint with awkward values everywhere: nothing may be rounded on the way.
RunCheckpoint sample() {
  RunCheckpoint c;
  c.solver = SolverKind::threed;
  c.config_toml = "[bending]\nmodulus = 1.0\n";
  c.step = 1234567;
  c.dt = 1.0 / 3.0;
  c.state = Eigen::VectorXd::LinSpaced(30, -1.0, 1.0).array().sin() / 7.0;
  c.state(3) = std::numeric_limits<double>::denorm_min();
  c.stepper = {123.456 + 1e-13, 7, 13, Eigen::VectorXd::Constant(30, std::numbers::pi), 98765, 11, 1.0 / 3e3, 4567, 89};
  c.history = {{"last_velocity", {0.1, 0.2, 0.3}}, {"empty", {}}, {"tracked_angles", {1e-300, -2.5e300}}};
  c.initial = {4.18879020478639, 12.566370614359172, 0.1 + 0.2, 1.0 / 7.0, 0.5};
  c.max_volume_change = 3.3e-17;
  c.timeseries = "t,volume\n0,4.1887902047863905\n0.1,4.18879\n";
  c.wall_seconds = 12.5;
  return c;
}

TEST(Checkpoint, RoundTripIsBitForBit) {
  const fs::path file = scratch_dir() / "checkpoint.bin";
  const RunCheckpoint a = sample();
  write_checkpoint(file, a);
  const RunCheckpoint b = read_checkpoint(file);
  EXPECT_EQ(b.solver, a.solver);
  EXPECT_EQ(b.config_toml, a.config_toml);
  EXPECT_EQ(b.step, a.step);
  EXPECT_EQ(b.dt, a.dt);
  EXPECT_EQ(b.state, a.state);
  EXPECT_EQ(b.stepper.rho, a.stepper.rho);
  EXPECT_EQ(b.stepper.steps_since_estimate, a.stepper.steps_since_estimate);
  EXPECT_EQ(b.stepper.refresh_interval, a.stepper.refresh_interval);
  EXPECT_EQ(b.stepper.direction, a.stepper.direction);
  EXPECT_EQ(b.stepper.evaluations, a.stepper.evaluations);
  EXPECT_EQ(b.stepper.stages, a.stepper.stages);
  EXPECT_EQ(b.stepper.substep, a.stepper.substep);
  EXPECT_EQ(b.stepper.substeps, a.stepper.substeps);
  EXPECT_EQ(b.stepper.rejections, a.stepper.rejections);
  EXPECT_EQ(b.history, a.history);
  EXPECT_EQ(b.initial.volume, a.initial.volume);
  EXPECT_EQ(b.initial.a, a.initial.a);
  EXPECT_EQ(b.initial.D, a.initial.D);
  EXPECT_EQ(b.max_volume_change, a.max_volume_change);
  EXPECT_EQ(b.timeseries, a.timeseries);
  EXPECT_EQ(b.wall_seconds, a.wall_seconds);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(Checkpoint, HeaderIsHumanReadable) {
  const fs::path file = scratch_dir() / "checkpoint.bin";
  write_checkpoint(file, sample());
  const std::string text = read_all(file);
  EXPECT_TRUE(text.starts_with("bendcap-checkpoint 1\n"));
  for (const char* line : {"\nsolver: threed\n", "\nstep: 1234567\n", "\nstate_size: 30\n", "\nstate_fnv1a64: ",
                           "\nbyte_order: ", "\npayload: "}) {
    EXPECT_NE(text.find(line), std::string::npos) << line;
  }
}

/// The message of the CheckpointError that reading `file` throws ("" if none).
std::string read_error(const fs::path& file) {
  try {
    read_checkpoint(file);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, TruncatedDamagedOrForeignFilesAreRejectedNamingTheFile) {
  const fs::path dir = scratch_dir();
  write_checkpoint(dir / "good.bin", sample());
  const std::string bytes = read_all(dir / "good.bin");

  write_file_atomic(dir / "truncated.bin", bytes.substr(0, bytes.size() - 1));
  EXPECT_NE(read_error(dir / "truncated.bin").find("truncated.bin: truncated or damaged"), std::string::npos);
  std::string flipped = bytes;
  flipped[flipped.size() - 5] ^= 0x10;
  write_file_atomic(dir / "flipped.bin", flipped);
  EXPECT_NE(read_error(dir / "flipped.bin").find("checksum mismatch"), std::string::npos);
  write_file_atomic(dir / "config.toml", "[bending]\nmodulus = 1.0\n");
  EXPECT_NE(read_error(dir / "config.toml").find("not a bendcap checkpoint"), std::string::npos);
  write_file_atomic(dir / "header_only.bin", bytes.substr(0, 40));
  EXPECT_NE(read_error(dir / "header_only.bin").find("header_only.bin: damaged"), std::string::npos);
  EXPECT_NE(read_error(dir / "missing.bin").find("missing.bin: no such checkpoint file"), std::string::npos);
  EXPECT_NE(read_error(dir).find("is a directory"), std::string::npos);
}

TEST(Checkpoint, NonRegularFilesAreRefusedUnopened) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(mkfifo((dir / "fifo.bin").c_str(), 0600), 0);
  for (const fs::path& file : {fs::path("/dev/null"), fs::path("/dev/zero"), dir / "fifo.bin"}) {
    EXPECT_EQ(read_error(file), file.string() + ": not a regular file (a FIFO, device or socket), expected a checkpoint file");
  }
  fs::remove_all(dir);
}

/// A checkpoint file `bytes` with entry `name`'s double number `index` set to `v`, and the payload
/// checksum recomputed: a file that is not damaged but made (or edited) by hand.
std::string with_number(std::string bytes, const std::string& name, double v, std::size_t index = 0) {
  const std::size_t payload_line = bytes.find("\npayload: ") + 1;
  const std::size_t payload = bytes.find('\n', payload_line) + 1;
  const std::uint32_t length = static_cast<std::uint32_t>(name.size());
  std::string entry(reinterpret_cast<const char*>(&length), sizeof length);
  entry += name + '\x01';  // the kind byte of a doubles entry
  const std::size_t at = bytes.find(entry, payload);
  EXPECT_NE(at, std::string::npos) << name;
  std::memcpy(&bytes[at + entry.size() + sizeof(std::uint64_t) + index * sizeof(double)], &v, sizeof v);
  return restamped_checkpoint(std::move(bytes));
}

// A checksum proves the file undamaged, not its values sane: a step of NaN looped forever, -5 wrote
// rows at negative times. Every field is checked and the message names it.
TEST(Checkpoint, FieldsOutOfTheirRangeAreRefusedNamingTheField) {
  const fs::path dir = scratch_dir();
  write_checkpoint(dir / "good.bin", sample());
  const std::string good = read_all(dir / "good.bin");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const struct {
    const char* name;
    double value;
    std::size_t index;
    const char* expect;
  } cases[] = {
      {"step", nan, 0, "field 'step' is nan (expected a whole number in 0..1000000000)"},
      {"step", -5.0, 0, "field 'step' is -5 (expected a whole number"},
      {"step", 2.5, 0, "field 'step' is 2.5"},
      {"step", 1e300, 0, "field 'step' is 1.0000000000000001e+300"},
      {"dt", -0.1, 0, "field 'dt' is -0.10000000000000001 (expected a finite number"},
      {"dt", inf, 0, "field 'dt' is inf"},
      {"state", nan, 4, "field 'state' has a non-finite entry 4 of 30"},
      {"stepper.rho", nan, 0, "field 'stepper.rho' is nan"},
      {"stepper.steps_since_estimate", -1.0, 0, "field 'stepper.steps_since_estimate' is -1"},
      {"stepper.refresh_interval", 0.0, 0, "field 'stepper.refresh_interval' is 0"},
      {"stepper.direction", inf, 29, "field 'stepper.direction' has a non-finite entry 29 of 30"},
      {"stepper.evaluations", nan, 0, "field 'stepper.evaluations' is nan"},
      {"stepper.stages", 1e6, 0, "field 'stepper.stages' is 1000000 (expected a whole number in 1..500)"},
      {"stepper.substep", -1.0, 0, "field 'stepper.substep' is -1 (expected a finite number"},
      {"stepper.substeps", 2.5, 0, "field 'stepper.substeps' is 2.5"},
      {"stepper.rejections", nan, 0, "field 'stepper.rejections' is nan"},
      {"initial", 0.0, 0, "field 'initial' has a volume <= 0"},
      {"initial", nan, 3, "field 'initial' has a non-finite entry 3 of 5"},
      {"max_volume_change", -1.0, 0, "field 'max_volume_change' is -1"},
      {"wall_seconds", nan, 0, "field 'wall_seconds' is nan"},
      {"history.tracked_angles", inf, 1, "field 'history.tracked_angles' has a non-finite entry 1 of 2"},
  };
  for (const auto& c : cases) {
    write_file_atomic(dir / "edited.bin", with_number(good, c.name, c.value, c.index));
    const std::string message = read_error(dir / "edited.bin");
    EXPECT_NE(message.find((dir / "edited.bin").string() + ": damaged checkpoint: " + c.expect), std::string::npos)
        << c.name << " = " << c.value << ": " << message;
  }
  // The same edit back to the written value reads: the edit itself is sound.
  write_file_atomic(dir / "edited.bin", with_number(good, "step", 1234567.0));
  EXPECT_EQ(read_error(dir / "edited.bin"), "");
  fs::remove_all(dir);
}

// A checkpoint written before time.tolerance existed has no sub-step fields (here: their names
// changed, so the reader finds none): its run took fixed steps, and it reads with no sub-step
// proposed and none counted.
TEST(Checkpoint, OneWithoutTheSubstepFieldsReadsAsFixedSteps) {
  const fs::path dir = scratch_dir();
  write_checkpoint(dir / "good.bin", sample());
  std::string bytes = read_all(dir / "good.bin");
  for (const std::string name : {"stepper.substep", "stepper.substeps", "stepper.rejections"}) {
    const std::uint32_t length = static_cast<std::uint32_t>(name.size());
    const std::string entry = std::string(reinterpret_cast<const char*>(&length), sizeof length) + name + '\x01';
    const std::size_t at = bytes.find(entry);
    ASSERT_NE(at, std::string::npos) << name;
    bytes[at + sizeof length] = 'S';  // "Stepper.…": an entry the reader does not know
  }
  write_file_atomic(dir / "old.bin", restamped_checkpoint(std::move(bytes)));
  const RunCheckpoint c = read_checkpoint(dir / "old.bin");
  EXPECT_EQ(c.stepper.substep, 0.0);
  EXPECT_EQ(c.stepper.substeps, 0);
  EXPECT_EQ(c.stepper.rejections, 0);
  EXPECT_EQ(c.stepper.stages, sample().stepper.stages);
}

// The readable header (outside the payload checksum) must say what the payload holds.
TEST(Checkpoint, AHeaderThatDisagreesWithThePayloadIsRefused) {
  const fs::path dir = scratch_dir();
  write_checkpoint(dir / "good.bin", sample());
  const std::string good = read_all(dir / "good.bin");
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string bytes = good;
    const std::size_t at = bytes.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    write_file_atomic(dir / "edited.bin", bytes.replace(at, from.size(), to));
    return read_error(dir / "edited.bin");
  };
  EXPECT_NE(edited("\nstep: 1234567\n", "\nstep: 5\n")
                .find("the header disagrees with the payload in 'step': the header says 'step: 5', the payload "
                      "'step: 1234567'"),
            std::string::npos);
  EXPECT_NE(edited("\nstate_size: 30\n", "\nstate_size: 31\n").find("in 'state_size'"), std::string::npos);
  EXPECT_NE(edited("\nstate_fnv1a64: ", "\nstate_fnv1a64: 0").find("in 'state_fnv1a64'"), std::string::npos);
  EXPECT_NE(edited("\nsolver: threed\n", "\nsolver: axisym\n").find("in 'solver'"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RestartConflicts, NameEveryKeyThatMayNotChange) {
  EXPECT_TRUE(restart_conflicts({}).empty());
  std::vector<ConfigDifference> d = {{"time.t_end", "0.75", "10.0"},
                                     {"time.volume_change_limit", "0.05", "0.2"},
                                     {"output.every", "0.01", "0.5"},
                                     {"output.checkpoint_every", "0.0", "1.0"},
                                     {"output.vtk", "true", "false"}};
  EXPECT_TRUE(restart_conflicts(d).empty()) << "only t_end, volume_change_limit and output.* changed";
  d.push_back({"discretization.level", "3", "2"});
  d.push_back({"time.dt", "5e-04", "1e-04"});
  const std::vector<std::string> c = restart_conflicts(d);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], "discretization.level (checkpoint 3, now 2)");
  EXPECT_EQ(c[1], "time.dt (checkpoint 5e-04, now 1e-04)");
}

TEST(StateChecks, NonFiniteEntriesAreFoundInThisOptimisedBuild) {
  // The numbers come from a volatile so that the compiler cannot see them at compile time.
  volatile double zero = 0.0;
  Eigen::VectorXd v = Eigen::VectorXd::Ones(10);
  EXPECT_EQ(first_non_finite(v), -1);
  v(7) = zero / zero;  // NaN
  EXPECT_EQ(first_non_finite(v), 7);
  v(2) = 1.0 / zero;  // +inf
  EXPECT_EQ(first_non_finite(v), 2);
  v(2) = 1.0, v(7) = -1.0 / zero;
  EXPECT_EQ(first_non_finite(v), 7);
}

TEST(StateChecks, VolumeBeyondTheLimitOrNanFails) {
  EXPECT_EQ(volume_trouble(1.04, 1.0, 0.05), "");
  EXPECT_NE(volume_trouble(1.06, 1.0, 0.05).find("runaway volume change"), std::string::npos);
  EXPECT_NE(volume_trouble(0.94, 1.0, 0.05), "");
  EXPECT_NE(volume_trouble(std::nan(""), 1.0, 0.05), "");
}

TEST(CsvWriterContinuation, ReplacesTheFileWithTheRowsToContinueFromAndAppends) {
  const fs::path file = scratch_dir() / "timeseries.csv";
  std::string written;
  {
    CsvWriter csv(file, {"t", "D"});
    csv.row(std::vector<double>{0.0, 0.5});
    written = csv.contents();
    csv.row(std::vector<double>{0.25, 0.25});  // a row after the checkpoint: must disappear
  }
  EXPECT_EQ(written, "t,D\n0,0.5\n");
  CsvWriter again(file, {"t", "D"}, written);
  again.row(std::vector<double>{0.25, 0.375});
  EXPECT_EQ(read_all(file), "t,D\n0,0.5\n0.25,0.375\n");
  EXPECT_EQ(again.contents(), read_all(file));
  EXPECT_THROW(CsvWriter(file, {"t", "volume"}, written), OutputError);
}

// The checkpoint fuzz target starts from these seeds (common/fuzz/); they must stay checkpoints the
// reader accepts, or the fuzzer would explore only the first refusal.
TEST(Checkpoint, TheFuzzSeedsAreCheckpointsTheReaderAccepts) {
  const fs::path seeds = fs::path(BENDCAP_SOURCE_DIR) / "data" / "fuzz" / "checkpoints";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(seeds)) {
    EXPECT_NO_THROW((void)read_checkpoint(entry.path())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 2) << "one axisymmetric and one 3D seed";
}

}  // namespace
}  // namespace bendcap
