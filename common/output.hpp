#pragma once
// Output helpers shared by the solver binaries: the output directory, crash-safe file writes,
// CSV tables and a small JSON builder for summary files. Every failure to create, open or write
// is an OutputError naming the path.

#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace bendcap {

/// A failure to prepare or write an output; what() names the path concerned.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The lock file of an output directory (DIR/.bendcap.lock): it holds "PID HOST" of the run that
/// holds the lock. It stays after the run; a directory holding nothing else counts as empty.
inline constexpr std::string_view kOutputLockFile = ".bendcap.lock";

/// An exclusive lock on an output directory for the lifetime of the object:
/// flock(LOCK_EX | LOCK_NB) on DIR/.bendcap.lock. The kernel releases it when the process ends,
/// however it ends, so the lock file of a dead run never blocks. Move-only.
class OutputDirLock {
 public:
  /// Takes the lock (creating the lock file) and writes this process's pid and host into it.
  /// OutputError "output directory DIR is in use by another run (pid N on HOST, ...)" when another
  /// process holds it; OutputError naming the file when it cannot be created.
  explicit OutputDirLock(const std::filesystem::path& dir);
  OutputDirLock(OutputDirLock&& other) noexcept;
  OutputDirLock& operator=(OutputDirLock&&) = delete;
  ~OutputDirLock();

 private:
  int fd_ = -1;
};

/// Prepares an output directory: creates it (with parents), locks it (OutputDirLock), then, if it
/// is non-empty (the lock file aside) and !overwrite, throws "output directory DIR is not empty
/// (use --overwrite)". With overwrite the existing files are kept (and overwritten one by one as
/// the run writes them). A location that cannot be created or written is an OutputError naming
/// it. The run holds the returned lock for as long as it writes into DIR.
[[nodiscard]] OutputDirLock prepare_output_dir(const std::filesystem::path& dir, bool overwrite);

/// Writes a whole file atomically: to "path.tmp", then renames it to path, so that a crash never
/// leaves a half-written file under the final name.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// A number as CSV text: the shortest form that reads back to the same double (0.025, not
/// 0.025000000000000001); nan, inf, -inf otherwise.
std::string csv_number(double v);

/// A CSV file written row by row: the header on construction, then one line per row(), flushed
/// after each row so that a crash loses nothing already written.
class CsvWriter {
 public:
  /// Creates (truncates) the file and writes the header. Column names must be non-empty and
  /// contain no comma, quote or line break (std::invalid_argument).
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns);
  /// Continues a table from a checkpoint: writes `written` (header and rows, as contents()
  /// returned them) atomically, replacing whatever the file held, then appends. OutputError
  /// unless `written` starts with this header line.
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, const std::string& written);

  /// Appends one row; values.size() must equal the column count, else std::invalid_argument.
  void row(std::span<const double> values);
  const std::vector<std::string>& columns() const { return columns_; }
  /// Everything written so far, header included, exactly as on disk.
  const std::string& contents() const { return contents_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::string contents_;
};

/// Writes a whole table (header + rows) atomically; every row must have one value per column
/// (std::invalid_argument).
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows);

/// Minimal JSON builder for summary files: an object whose keys keep their insertion order.
/// Setting an existing key replaces its value in place. Non-finite doubles become null;
/// strings are escaped.
class JsonObject {
 public:
  JsonObject& set(std::string key, double v);
  JsonObject& set(std::string key, long long v);
  JsonObject& set(std::string key, int v) { return set(std::move(key), static_cast<long long>(v)); }
  JsonObject& set(std::string key, bool v);
  JsonObject& set(std::string key, std::string_view v);
  JsonObject& set(std::string key, const char* v) { return set(std::move(key), std::string_view(v)); }
  JsonObject& set(std::string key, const std::vector<double>& v);
  JsonObject& set(std::string key, const JsonObject& v);
  /// Already formatted JSON (e.g. to_json(params)); re-indented to its depth by dump().
  JsonObject& set_raw(std::string key, std::string json_text);

  /// The object as JSON text: indent > 0 puts one key per line, indented by `indent` spaces per
  /// level; indent == 0 gives one line.
  std::string dump(int indent = 2) const;

 private:
  struct Entry {
    std::string key;
    std::string text;                            ///< the value as JSON text, unless `object`
    std::shared_ptr<const JsonObject> object;    ///< a nested object, laid out by dump()
  };
  JsonObject& put(std::string key, std::string text, std::shared_ptr<const JsonObject> object);
  void dump_to(std::string& out, int indent, int depth) const;
  std::vector<Entry> entries_;
};

/// s with the five XML special characters (& < > " ') escaped: for XML and HTML text and
/// attribute values.
std::string xml_escape(std::string_view s);

/// A string as a JSON string literal (quoted and escaped).
std::string json_string(std::string_view s);
/// A number as JSON text: the shortest text that reads back exactly, with ".0" added to
/// integral values so they stay floats; null when not finite.
std::string json_number(double v);

/// The time in snapshot file names, "t0.2500" (both solvers: meridian_t0.2500.csv,
/// trace_z0_t0.2500.csv, ...). It keeps 4 decimals: the configuration refuses snapshot times
/// whose steps would share a name.
std::string snapshot_stamp(double t);

}  // namespace bendcap
