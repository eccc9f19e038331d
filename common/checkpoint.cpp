#include "common/checkpoint.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/bounded_input.hpp"
#include "common/config.hpp"
#include "common/output.hpp"
#include "common/time_steps.hpp"

namespace bendcap {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "bendcap-checkpoint 1";
constexpr std::string_view kByteOrder = std::endian::native == std::endian::little ? "little" : "big";

/// FNV-1a, 64 bits (Fowler, Noll & Vo): a cheap checksum that catches truncation and damage.
std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;  // the FNV-1a 64-bit offset basis
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;  // the FNV 64-bit prime
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// The kind byte of a payload entry.
enum EntryKind : std::uint8_t { kTextEntry = 0, kDoublesEntry = 1 };

/// The payload: named text and double-array entries, in a fixed order.
class PayloadWriter {
 public:
  void text(std::string_view name, std::string_view value) { entry(name, kTextEntry, value.size(), value.data(), value.size()); }
  void numbers(std::string_view name, const double* v, std::size_t n) { entry(name, kDoublesEntry, n, v, n * sizeof(double)); }
  void numbers(std::string_view name, const std::vector<double>& v) { numbers(name, v.data(), v.size()); }
  void number(std::string_view name, double v) { numbers(name, &v, 1); }
  const std::string& bytes() const { return out_; }

 private:
  template <class T>
  void raw(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void entry(std::string_view name, std::uint8_t kind, std::uint64_t count, const void* data, std::size_t size) {
    raw(static_cast<std::uint32_t>(name.size()));
    out_.append(name);
    raw(kind);
    raw(count);
    if (size > 0) out_.append(static_cast<const char*>(data), size);  // data may be null when empty
  }
  std::string out_;
};

/// Reads the entries of a payload into maps by name; a malformed payload is a CheckpointError.
struct PayloadReader {
  std::map<std::string, std::string> texts;
  std::map<std::string, std::vector<double>> arrays;

  PayloadReader(std::string_view bytes, const std::string& file) {
    std::size_t at = 0;
    const auto take = [&](std::size_t n) {
      if (n > bytes.size() - at) throw CheckpointError(file + ": damaged checkpoint (an entry runs past the end)");
      const std::string_view s = bytes.substr(at, n);
      at += n;
      return s;
    };
    const auto scalar = [&]<class T>(T) {
      T v;
      std::memcpy(&v, take(sizeof v).data(), sizeof v);
      return v;
    };
    while (at < bytes.size()) {
      const std::string name(take(scalar(std::uint32_t{})));
      const auto kind = scalar(std::uint8_t{});
      const auto count = scalar(std::uint64_t{});
      if (kind == kTextEntry) {
        texts[name] = std::string(take(count));
      } else if (kind == kDoublesEntry && count <= bytes.size() / sizeof(double)) {
        std::vector<double>& v = arrays[name];
        v.resize(count);
        const std::string_view data = take(count * sizeof(double));
        // An empty vector's data() may be null, and memcpy from or to null is undefined even
        // for 0 bytes (found by UBSan).
        if (count > 0) std::memcpy(v.data(), data.data(), data.size());
      } else {
        throw CheckpointError(file + ": damaged checkpoint (entry '" + name + "' is malformed)");
      }
    }
  }
  const std::string& text(const std::string& name, const std::string& file) const {
    const auto it = texts.find(name);
    if (it == texts.end()) throw CheckpointError(file + ": incomplete checkpoint (no '" + name + "')");
    return it->second;
  }
  const std::vector<double>& numbers(const std::string& name, const std::string& file, std::size_t size = 0) const {
    const auto it = arrays.find(name);
    if (it == arrays.end()) throw CheckpointError(file + ": incomplete checkpoint (no '" + name + "')");
    if (size > 0 && it->second.size() != size) throw CheckpointError(file + ": damaged checkpoint ('" + name + "')");
    return it->second;
  }
  double number(const std::string& name, const std::string& file) const { return numbers(name, file, 1)[0]; }
};

constexpr std::string_view kHistoryPrefix = "history.";

/// The readable header of checkpoint `c` with this payload, ending in the "payload:" line.
std::string header_of(const RunCheckpoint& c, std::string_view payload) {
  char t[64];
  std::snprintf(t, sizeof t, "%.17g", double(c.step) * c.dt);
  std::string header = std::string(kMagic) + "\n";
  header += "# A bendcap run stopped after a whole step; continue it with --restart THIS_FILE --out DIR.\n";
  header += "solver: " + std::string(name_of(c.solver)) + "\n";
  header += "step: " + std::to_string(c.step) + "\n";
  header += "t: " + std::string(t) + "\n";
  header += "dt: " + csv_number(c.dt) + "\n";
  header += "state_size: " + std::to_string(c.state.size()) + "\n";
  // Two runs that agree bit for bit have the same state checksum: scripts compare this line.
  const std::string_view state_bytes(reinterpret_cast<const char*>(c.state.data()), c.state.size() * sizeof(double));
  header += "state_fnv1a64: " + hex(fnv1a64(state_bytes)) + "\n";
  header += "byte_order: " + std::string(kByteOrder) + "\n";
  header += "payload: " + std::to_string(payload.size()) + " fnv1a64 " + hex(fnv1a64(payload)) + "\n";
  return header;
}

/// The first line of `written` that differs from `expected` (both headers), as "KEY: the header
/// says A, the payload B", or "" when they agree.
std::string header_mismatch(std::string_view written, std::string_view expected) {
  std::istringstream a{std::string(written)}, b{std::string(expected)};
  for (std::string x, y; std::getline(b, y);) {
    if (!std::getline(a, x)) x = "(missing)";
    if (x == y) continue;
    const std::size_t colon = y.find(':');
    const std::string key = colon == std::string::npos ? y : y.substr(0, colon);
    return "'" + key + "': the header says '" + x + "', the payload '" + y + "'";
  }
  return "";
}

/// A count stored as a double: a whole number in [lo, hi], else a CheckpointError naming it.
long whole_number(double v, double lo, double hi, const std::string& name, const std::string& file) {
  if (!(v >= lo && v <= hi && v == std::floor(v))) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.17g (expected a whole number in %.17g..%.17g)", v, lo, hi);
    throw CheckpointError(file + ": damaged checkpoint: field '" + name + "' is " + buf);
  }
  return static_cast<long>(v);
}

/// A real field: finite and in [lo, hi], else a CheckpointError naming it.
double real_number(double v, double lo, double hi, const std::string& name, const std::string& file) {
  if (!(std::isfinite(v) && v >= lo && v <= hi)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.17g (expected a finite number in [%.17g, %.17g])", v, lo, hi);
    throw CheckpointError(file + ": damaged checkpoint: field '" + name + "' is " + buf);
  }
  return v;
}

/// Every entry of an array field finite, else a CheckpointError naming it and the entry.
void all_finite(const std::vector<double>& v, const std::string& name, const std::string& file) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw CheckpointError(file + ": damaged checkpoint: field '" + name + "' has a non-finite entry " +
                            std::to_string(i) + " of " + std::to_string(v.size()));
    }
  }
}

}  // namespace

void write_checkpoint(const fs::path& path, const RunCheckpoint& c) {
  PayloadWriter p;
  p.text("solver", name_of(c.solver));
  p.text("config", c.config_toml);
  p.number("step", static_cast<double>(c.step));  // exact: steps stay far below 2^53
  p.number("dt", c.dt);
  p.numbers("state", c.state.data(), static_cast<std::size_t>(c.state.size()));
  p.number("stepper.rho", c.stepper.rho);
  p.number("stepper.steps_since_estimate", static_cast<double>(c.stepper.steps_since_estimate));
  p.number("stepper.refresh_interval", static_cast<double>(c.stepper.refresh_interval));
  p.numbers("stepper.direction", c.stepper.direction.data(), static_cast<std::size_t>(c.stepper.direction.size()));
  p.number("stepper.evaluations", static_cast<double>(c.stepper.evaluations));
  p.number("stepper.stages", c.stepper.stages);
  p.number("stepper.substep", c.stepper.substep);
  p.number("stepper.substeps", static_cast<double>(c.stepper.substeps));
  p.number("stepper.rejections", static_cast<double>(c.stepper.rejections));
  const ShapeDiagnostics& d = c.initial;
  p.numbers("initial", std::vector<double>{d.volume, d.area, d.a, d.b, d.D});
  p.number("max_volume_change", c.max_volume_change);
  p.number("wall_seconds", c.wall_seconds);
  p.text("timeseries", c.timeseries);
  for (const auto& [name, values] : c.history) p.numbers(std::string(kHistoryPrefix) + name, values);

  write_file_atomic(path, header_of(c, p.bytes()) + p.bytes());
}

RunCheckpoint read_checkpoint(const fs::path& path) {
  const BoundedInput input =
      read_bounded_input(path, {"a checkpoint file", "no such checkpoint file", "a checkpoint", kMaxCheckpointBytes});
  if (!input.problem.empty()) throw CheckpointError(input.problem);
  return parse_checkpoint(input.bytes, path.string());
}

std::string restamped_checkpoint(std::string bytes) {
  const std::size_t line = bytes.find("\npayload: ");
  if (line == std::string::npos) return bytes;
  const std::size_t end = bytes.find('\n', line + 1);
  if (end == std::string::npos) return bytes;
  const std::string_view payload = std::string_view(bytes).substr(end + 1);
  const std::string stamp = "\npayload: " + std::to_string(payload.size()) + " fnv1a64 " + hex(fnv1a64(payload));
  return bytes.replace(line, end - line, stamp);
}

RunCheckpoint parse_checkpoint(std::string_view bytes_view, const std::string& file) {
  const std::string bytes(bytes_view);
  if (!bytes.starts_with(std::string(kMagic) + "\n")) {
    throw CheckpointError(file + ": not a bendcap checkpoint (expected a first line '" + std::string(kMagic) + "')");
  }
  // Header lines up to and including "payload: ...".
  std::size_t at = 0, payload_size = 0;
  std::string checksum, byte_order;
  for (std::size_t end; (end = bytes.find('\n', at)) != std::string::npos;) {
    const std::string line = bytes.substr(at, end - at);
    at = end + 1;
    if (line.starts_with("byte_order: ")) byte_order = line.substr(12);
    if (line.starts_with("payload: ")) {
      std::istringstream fields(line.substr(9));
      std::string label;
      fields >> payload_size >> label >> checksum;
      if (!fields || label != "fnv1a64") throw CheckpointError(file + ": damaged checkpoint header ('" + line + "')");
      break;
    }
  }
  if (checksum.empty()) throw CheckpointError(file + ": damaged checkpoint (no payload line)");
  if (byte_order != kByteOrder) {
    throw CheckpointError(file + ": written on a " + byte_order + "-endian machine, this one is " +
                          std::string(kByteOrder) + "-endian");
  }
  if (bytes.size() - at != payload_size) {
    throw CheckpointError(file + ": truncated or damaged checkpoint (payload of " + std::to_string(bytes.size() - at) +
                          " bytes, the header says " + std::to_string(payload_size) + ")");
  }
  const std::string_view payload = std::string_view(bytes).substr(at);
  if (hex(fnv1a64(payload)) != checksum) throw CheckpointError(file + ": damaged checkpoint (checksum mismatch)");

  const PayloadReader r(payload, file);
  RunCheckpoint c;
  const std::string& solver = r.text("solver", file);
  if (solver == name_of(SolverKind::axisym)) {
    c.solver = SolverKind::axisym;
  } else if (solver == name_of(SolverKind::threed)) {
    c.solver = SolverKind::threed;
  } else {
    throw CheckpointError(file + ": unknown solver '" + solver + "'");
  }
  c.config_toml = r.text("config", file);
  // Every field checked before use: finite, in range, sizes consistent with each other and with
  // the header (the payload checksum guards against damage, not against a file made by hand).
  c.step = whole_number(r.number("step", file), 0.0, kMaxSteps, "step", file);
  c.dt = real_number(r.number("dt", file), std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                     "dt", file);
  const std::vector<double>& state = r.numbers("state", file);
  if (state.empty()) throw CheckpointError(file + ": damaged checkpoint: field 'state' is empty");
  all_finite(state, "state", file);
  c.state = Eigen::Map<const Eigen::VectorXd>(state.data(), static_cast<Eigen::Index>(state.size()));
  c.stepper.rho = real_number(r.number("stepper.rho", file), 0.0, std::numeric_limits<double>::max(), "stepper.rho", file);
  c.stepper.steps_since_estimate =
      whole_number(r.number("stepper.steps_since_estimate", file), 0.0, kMaxSteps, "stepper.steps_since_estimate", file);
  c.stepper.refresh_interval =
      whole_number(r.number("stepper.refresh_interval", file), 1.0, kMaxSteps, "stepper.refresh_interval", file);
  const std::vector<double>& direction = r.numbers("stepper.direction", file);
  if (!direction.empty() && direction.size() != state.size()) {
    throw CheckpointError(file + ": damaged checkpoint: field 'stepper.direction' has " +
                          std::to_string(direction.size()) + " entries, the state " + std::to_string(state.size()));
  }
  all_finite(direction, "stepper.direction", file);
  c.stepper.direction = Eigen::Map<const Eigen::VectorXd>(direction.data(), static_cast<Eigen::Index>(direction.size()));
  c.stepper.evaluations = whole_number(r.number("stepper.evaluations", file), 0.0, 9e15, "stepper.evaluations", file);
  c.stepper.stages = static_cast<int>(
      whole_number(r.number("stepper.stages", file), 1.0, TimeStepper::kMaxStages, "stepper.stages", file));
  // The sub-step fields came with time.tolerance: a checkpoint written before has none, and its run
  // took fixed steps (0: no sub-step proposed yet).
  if (r.arrays.contains("stepper.substep")) {
    c.stepper.substep = real_number(r.number("stepper.substep", file), 0.0, std::numeric_limits<double>::max(),
                                    "stepper.substep", file);
    c.stepper.substeps = whole_number(r.number("stepper.substeps", file), 0.0, 9e15, "stepper.substeps", file);
    c.stepper.rejections = whole_number(r.number("stepper.rejections", file), 0.0, 9e15, "stepper.rejections", file);
  }
  const std::vector<double>& d = r.numbers("initial", file, 5);
  all_finite(d, "initial", file);
  if (!(d[0] > 0.0)) throw CheckpointError(file + ": damaged checkpoint: field 'initial' has a volume <= 0");
  c.initial = {d[0], d[1], d[2], d[3], d[4]};
  c.max_volume_change = real_number(r.number("max_volume_change", file), 0.0, std::numeric_limits<double>::max(),
                                    "max_volume_change", file);
  c.wall_seconds = real_number(r.number("wall_seconds", file), 0.0, std::numeric_limits<double>::max(),
                               "wall_seconds", file);
  c.timeseries = r.text("timeseries", file);
  if (!c.timeseries.starts_with("t,")) {
    throw CheckpointError(file + ": damaged checkpoint: field 'timeseries' does not start with the header 't,...'");
  }
  for (const auto& [name, values] : r.arrays) {
    if (!name.starts_with(kHistoryPrefix)) continue;
    all_finite(values, name, file);
    c.history[name.substr(kHistoryPrefix.size())] = values;
  }
  // The readable header (step, t, dt, state size and checksum) must say what the payload holds.
  if (const std::string why = header_mismatch(std::string_view(bytes).substr(0, at), header_of(c, payload));
      !why.empty()) {
    throw CheckpointError(file + ": damaged checkpoint: the header disagrees with the payload in " + why);
  }
  return c;
}

bool may_change_on_restart(const std::string& key) {
  return key == "time.t_end" || key == "time.volume_change_limit" || key.starts_with("output.");
}

std::vector<std::string> restart_conflicts(const std::vector<ConfigDifference>& differences) {
  std::vector<std::string> conflicts;
  for (const ConfigDifference& d : differences)
    if (!may_change_on_restart(d.key)) conflicts.push_back(d.key + " (checkpoint " + d.before + ", now " + d.after + ")");
  return conflicts;
}

}  // namespace bendcap
