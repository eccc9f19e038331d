#pragma once
// Checkpoints: everything a run needs to continue bit for bit, in one file written atomically.
//
// File layout (version 1): a human-readable header of "key: value" lines, starting with
// "bendcap-checkpoint 1" and ending with "payload: BYTES fnv1a64 HEX", then BYTES of binary
// payload: a sequence of named entries, each
//   u32 name length, name, u8 kind (0 text, 1 doubles), u64 count, count bytes or count doubles
// in the machine's byte order (the header names it; a checkpoint moves between machines of the
// same byte order only). The FNV-1a checksum of the payload catches truncated or damaged files.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/config.hpp"
#include "common/diagnostics.hpp"
#include "common/parameters.hpp"
#include "common/time_integrators.hpp"

namespace bendcap {

/// A checkpoint that cannot be used: missing, unreadable, damaged, or made by an incompatible
/// run. what() names the file and what is wrong. A user error (exit code 2).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The mutable history a model carries between velocity evaluations (3D: the GMRES warm start,
/// the last solve, the tracked tank-treading angles), as named arrays of doubles.
using ModelHistory = std::map<std::string, std::vector<double>>;

/// The state of a run after a whole step.
struct RunCheckpoint {
  SolverKind solver = SolverKind::axisym;
  std::string config_toml;       ///< to_toml of the run's resolved parameters
  long step = 0;                 ///< steps taken
  double dt = 0.0;               ///< the step used: t = step * dt
  Eigen::VectorXd state;         ///< the model's state vector after `step` steps
  TimeStepper::State stepper;    ///< the integrator's internal state
  ModelHistory history;          ///< the model's mutable history
  ShapeDiagnostics initial;      ///< diagnostics of the initial state (volume change reference)
  double max_volume_change = 0.0;
  std::string timeseries;        ///< timeseries.csv as written so far: header and rows
  double wall_seconds = 0.0;     ///< wall time spent up to this checkpoint
};

/// Writes `c` to `path` atomically (path.tmp, then rename). OutputError on failure.
void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& c);

/// The largest checkpoint read_checkpoint reads.
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{1} << 30;

/// Reads a checkpoint; CheckpointError naming the file when it is missing, not a regular file,
/// over kMaxCheckpointBytes, unreadable, not a bendcap checkpoint, of another version or byte
/// order, truncated or damaged, or when a field is out of its range (a non-finite or fractional
/// step, a negative dt, a state or power-method vector of the wrong size or with non-finite
/// entries, ...) or disagrees with the readable header; the message names the field.
RunCheckpoint read_checkpoint(const std::filesystem::path& path);

/// The checks of read_checkpoint on a checkpoint's bytes already in memory; `source` names them
/// in messages.
RunCheckpoint parse_checkpoint(std::string_view bytes, const std::string& source);

/// `bytes` with its "payload:" header line made to fit what follows it (size and checksum
/// recomputed; unchanged when there is no such line): a file edited by hand rather than damaged,
/// for the tests and the fuzz target that check every field behind the checksum.
std::string restamped_checkpoint(std::string bytes);

/// The keys whose values may differ between a checkpoint's configuration and a restart's: they
/// change neither the state nor how it evolves (time.t_end also changes the step; it is checked
/// separately through the step length).
bool may_change_on_restart(const std::string& key);

/// The differences that forbid continuing a run: "section.key (checkpoint A, now B)" for every
/// key outside may_change_on_restart among the differences from the checkpoint's configuration
/// to the restart's (config_differences). Empty when compatible.
std::vector<std::string> restart_conflicts(const std::vector<ConfigDifference>& differences);

}  // namespace bendcap
